"""``harmon eval``: generate every prompt of a file, evaluate its predicates and the contract.

Writes ``DIR/<id>/`` (the pipeline's output folder per prompt) and ``DIR/results.json``; the
whole of ``DIR`` appears at the end or not at all. A prompt whose generation fails is recorded as
failed with its error; the run goes on (it is a measurement), unless every prompt failed.
"""

from __future__ import annotations

import json
import logging
import signal
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, replace
from functools import cache
from multiprocessing import get_context
from pathlib import Path
from typing import Any

from harmon.errors import HarmonError
from harmon.evaluate.config import EvalOptions
from harmon.evaluate.contract import ContractResult, check_contract
from harmon.evaluate.predicates import PredicateResult
from harmon.evaluate.prompts import EvalPrompt, load_prompts
from harmon.evaluate.signals import Signals
from harmon.interrupts import interrupted
from harmon.io.atomic import atomic_output_dir
from harmon.io.config import plain, write_config
from harmon.kinematics import MotionKinematics
from harmon.motion.generators import generator_config, shared_generator
from harmon.pipeline import generate
from harmon.robots import RobotModel, load_robot
from harmon.types import RobotMotion

log = logging.getLogger(__name__)
RESULTS_FILE = "results.json"


class GenerationFailed(HarmonError):
    """Not one prompt could be generated: the options, not the prompts, are at fault."""

    def __init__(self, first_id: str, error: str) -> None:
        self.first_id = first_id
        self.error = error
        super().__init__(f"every prompt failed to generate; {first_id}: {error}")


@dataclass(frozen=True)
class PromptResult:
    id: str
    text: str
    predicates: tuple[PredicateResult, ...]
    contract: ContractResult | None  # None when generation failed
    seconds: float  # [s] generation and evaluation
    error: str | None = None  # why generation failed

    @property
    def predicates_passed(self) -> bool:
        return self.error is None and all(r.passed for r in self.predicates)

    @property
    def contract_passed(self) -> bool:
        return self.contract is not None and self.contract.passed

    @property
    def passed(self) -> bool:
        return self.predicates_passed and self.contract_passed

    def failure(self) -> str:
        """One line: the error, the first failing predicate and its measured value, or the contract."""
        if self.error is not None:
            return f"error: {self.error}"
        failing = [r.summary() for r in self.predicates if not r.passed]
        if not self.contract_passed and self.contract is not None:
            failing.append(f"contract: {self.contract.summary()}")
        return "; ".join(failing)

    def to_dict(self, raw_preds: tuple[dict[str, Any], ...] = ()) -> dict[str, Any]:
        preds = [r.to_dict() for r in self.predicates]
        for entry, raw in zip(preds, raw_preds):
            entry["pred"] = raw
        return {
            "id": self.id,
            "text": self.text,
            "passed": self.passed,
            "predicates_passed": self.predicates_passed,
            "contract_passed": self.contract_passed,
            "seconds": round(self.seconds, 3),
            "error": self.error,
            "folder": self.id,
            "predicates": preds,
            "contract": self.contract.to_dict() if self.contract else None,
        }


@dataclass(frozen=True)
class EvalRun:
    out: Path
    prompts: tuple[EvalPrompt, ...]
    results: tuple[PromptResult, ...]  # in file order
    seconds: float  # [s] wall time

    @property
    def passed(self) -> int:
        return sum(r.passed for r in self.results)

    def summary(self) -> dict[str, Any]:
        n = len(self.results)
        return {
            "passed": self.passed,
            "total": n,
            "pass_rate": self.passed / n if n else 0.0,
            "predicates_passed": sum(r.predicates_passed for r in self.results),
            "contract_passed": sum(r.contract_passed for r in self.results),
            "errors": sum(r.error is not None for r in self.results),
            "seconds": round(self.seconds, 2),
        }


def evaluate_motion(
    prompt: EvalPrompt, motion: RobotMotion, robot: RobotModel
) -> tuple[tuple[PredicateResult, ...], ContractResult]:
    """A prompt's predicate results and the contract check on one robot motion (one FK pass)."""
    kin = MotionKinematics.of(motion, robot)
    signals = Signals(motion, robot, kinematics=kin)
    return tuple(p.evaluate(signals) for p in prompt.preds), check_contract(motion, robot, kin)


def run_prompt(prompt: EvalPrompt, folder: Path, options: EvalOptions, robot: RobotModel) -> PromptResult:
    """Generate one prompt into ``folder`` and evaluate it; a failure is recorded, not raised."""
    start = time.perf_counter()
    try:
        config = generator_config(options.generator, options.generator_options)
        result = generate(
            prompt.text,
            folder,
            generator=options.generator,
            robot=robot,
            seed=options.seed,
            duration=options.duration,
            render=options.render,
            generator_options=config,
            motion_generator=shared_generator(config),  # loaded once per process
            edit=options.edit,
        )
        preds, contract = evaluate_motion(prompt, result.motion, robot)
    except Exception as exc:
        if interrupted(exc):  # a Ctrl-C that compiled code turned into another error stops the run
            raise KeyboardInterrupt() from exc
        log.warning("prompt %s failed: %s", prompt.id, exc, exc_info=not isinstance(exc, HarmonError))
        error = str(exc) if isinstance(exc, HarmonError) else f"{type(exc).__name__}: {exc}"
        return PromptResult(prompt.id, prompt.text, (), None, time.perf_counter() - start, error)
    return PromptResult(prompt.id, prompt.text, preds, contract, time.perf_counter() - start)


def run_eval(
    prompts_file: Path | str,
    out: Path | str,
    options: EvalOptions,
    *,
    robot: RobotModel,
    on_result: Callable[[PromptResult, int, int], None] | None = None,
    force: bool = False,
) -> EvalRun:
    """Evaluate every prompt of ``prompts_file`` on ``robot`` (``options.robot`` is its reference, for
    worker processes); ``on_result(result, done, total)`` reports progress."""
    options.edit.check()  # bad options and bad prompts fail before any work
    prompts = tuple(load_prompts(prompts_file, tuple(robot.spec.keypoints)))
    start = time.perf_counter()
    by_id: dict[str, PromptResult] = {}
    with atomic_output_dir(out, force=force) as tmp:
        for result in _run_all(prompts, tmp, options, robot):
            by_id[result.id] = result
            if on_result is not None:
                on_result(result, len(by_id), len(prompts))
        results = tuple(by_id[p.id] for p in prompts)
        failed = [r for r in results if r.error is not None]
        if len(failed) == len(results):
            raise GenerationFailed(failed[0].id, failed[0].error or "")
        run = EvalRun(Path(out), prompts, results, time.perf_counter() - start)
        _write_results(tmp / RESULTS_FILE, run, options)
        config = replace(options, generator_options=generator_config(options.generator, options.generator_options))
        write_config(tmp, "eval", {"prompts": prompts_file, **plain(config)})
    return run


def _run_all(prompts: tuple[EvalPrompt, ...], tmp: Path, options: EvalOptions, robot: RobotModel):
    if options.jobs <= 1 or len(prompts) <= 1:
        for prompt in prompts:
            yield run_prompt(prompt, tmp / prompt.id, options, robot)
        return
    jobs = min(options.jobs, len(prompts))
    with ProcessPoolExecutor(max_workers=jobs, mp_context=get_context("spawn"), initializer=_leave_ctrl_c) as pool:
        futures = [pool.submit(_run_in_worker, p, tmp / p.id, options) for p in prompts]
        for future in as_completed(futures):
            yield future.result()


@cache
def _worker_robot(reference: str) -> RobotModel:
    """The robot of a worker process, loaded once per process from its reference."""
    return load_robot(reference)


def _run_in_worker(prompt: EvalPrompt, folder: Path, options: EvalOptions) -> PromptResult:
    return run_prompt(prompt, folder, options, _worker_robot(options.robot))


def _leave_ctrl_c() -> None:
    """In a worker: Ctrl-C is the parent's to handle (it stops the pool and removes the output)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _write_results(path: Path, run: EvalRun, options: EvalOptions) -> None:
    data = {
        "summary": run.summary(),
        "options": {
            "generator": options.generator,
            "robot": options.robot,
            "seed": options.seed,
            "duration": options.duration,
            "render": options.render,
            "generator_options": plain(generator_config(options.generator, options.generator_options)),
            "edit": plain(options.edit),
            "jobs": options.jobs,
        },
        "prompts": [r.to_dict(p.raw_preds) for p, r in zip(run.prompts, run.results)],
    }
    path.write_text(json.dumps(data, indent=2, default=_json_default) + "\n")


def _json_default(value: Any) -> Any:
    return value.item() if hasattr(value, "item") else str(value)
