"""The one place Harmon's stages meet: text -> human motion -> robot -> edit -> render -> export.

Commands call these functions; each writes its outputs through a temporary folder that replaces
``out`` only when everything succeeded.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from harmon.cues import MotionCues
from harmon.io.atomic import atomic_output_dir
from harmon.io.motion_file import save_robot_motion
from harmon.io.report import Report
from harmon.retarget import RetargetResult, retarget
from harmon.robots import load_robot
from harmon.robots.registry import spec_reference
from harmon.types import HumanMotion, RobotMotion

log = logging.getLogger(__name__)

Progress = Callable[[str, int, int], None]  # (stage, done, total)


@dataclass(frozen=True)
class RunResult:
    """What a pipeline run produced."""

    out: Path
    motion: RobotMotion
    human: HumanMotion
    report: dict[str, Any]
    files: dict[str, Path] = field(default_factory=dict)


def _stage_progress(progress: Progress | None, stage: str) -> Callable[[int, int], None] | None:
    if progress is None:
        return None
    return lambda done, total: progress(stage, done, total)


def _write_core(tmp: Path, motion: RobotMotion, human: HumanMotion) -> dict[str, Path]:
    files = {"motion": save_robot_motion(motion, tmp / "motion.npz")}
    files["human_motion"] = tmp / "human_motion.npy"
    np.save(files["human_motion"], human.joints.astype(np.float32))
    return files


def _moved(files: dict[str, Path], out: Path) -> dict[str, Path]:
    """Paths of files written in the temporary folder, once it became ``out``."""
    return {k: Path(out) / p.name for k, p in files.items()}


def _retarget_stage(
    human: HumanMotion, robot: str, report: Report, progress: Progress | None, smpl_model: Path | None = None
) -> RetargetResult:
    model = load_robot(robot)
    with report.stage("retarget"):
        fit = None
        if smpl_model is not None and human.smpl is not None:
            from harmon.retarget.smpl_fit import fit_smpl_motion

            fit = fit_smpl_motion(human, smpl_model, model)
        result = retarget(human, model, fit=fit, progress=_stage_progress(progress, "retarget"))
    from harmon.quality import assess

    with report.stage("quality"):
        quality = assess(result.motion, human, targets=result.targets, robot=model)
    report.set("frames", result.motion.num_frames)
    report.set("fps", result.motion.fps)
    report.set("retarget", {**result.report, "quality": quality.as_dict()})
    return result


def _render_stage(
    tmp: Path, motion: RobotMotion, report: Report, progress: Progress | None, plan: dict[str, Any] | None = None
) -> dict[str, Path]:
    from harmon.render import render_motion

    with report.stage("render"):  # the sampled frames go to the plan's actions
        rendered = render_motion(motion, tmp, progress=_stage_progress(progress, "render"), plan=plan)
    report.set("render", rendered.summary())
    return {"video": tmp / "video.mp4", "frames": tmp / "frames.png"}


def retarget_file(
    path: Path,
    out: Path,
    *,
    robot: str = "gr1t1",
    format: str = "auto",
    sample: int = 0,
    smpl_model: Path | None = None,
    bvh_map: Path | None = None,
    fps: float | None = None,
    progress: Progress | None = None,
) -> RunResult:
    """Import a human motion file and retarget it onto ``robot``; writes motion.npz, report.json."""
    from harmon.motion import load_motion

    report = Report()
    spec = load_robot(robot).spec  # an unknown robot fails before any work
    with report.stage("import"):
        human = load_motion(path, format=format, sample=sample, smpl_model=smpl_model, bvh_map=bvh_map, fps=fps)
    result = _retarget_stage(human, robot, report, progress, smpl_model=smpl_model)
    report.set("source", str(path))
    report.set("robot", spec.name)
    report.set("robot_spec", spec_reference(spec))
    with atomic_output_dir(out) as tmp:
        files = _write_core(tmp, result.motion, human)
        report.write(tmp / "report.json")
    return RunResult(
        out=Path(out), motion=result.motion, human=human, report=report.to_dict(), files=_moved(files, out)
    )


@dataclass(frozen=True)
class EditOptions:
    """The editing stage's options (``mode`` "none" skips it)."""

    mode: str = "harmon"  # harmon | retarget-only | vlm-only | no-head-finger | none
    llm: str = "offline"  # offline | replay:DIR/agents | a model name at an OpenAI-compatible endpoint
    base_url: str | None = None
    primitives: str = "fixed"  # fixed | flexible

    def check(self) -> None:
        from harmon.edit import MODES

        if self.mode != "none" and self.mode not in MODES:
            from harmon.errors import UnknownNameError

            raise UnknownNameError("editing mode", self.mode, [*MODES, "none"])


@dataclass(frozen=True)
class ExecuteOptions:
    """The execution stage's options, for ``harmon generate --execute``."""

    rate: float = 50.0  # [Hz]
    sim: bool = False
    backend: str = "dry-run"


def _edit_stage(
    tmp: Path,
    result: RetargetResult,
    text: str,
    edit: EditOptions,
    report: Report,
    progress: Progress | None,
    cues: MotionCues | None = None,
) -> RobotMotion:
    if edit.mode == "none":
        report.set("edit", {"mode": "none"})
        return result.motion
    from harmon.edit import edit_motion

    with report.stage("edit"):
        edited = edit_motion(
            result.motion,
            text=text,
            out_dir=tmp,
            llm=edit.llm,
            base_url=edit.base_url,
            mode=edit.mode,
            primitives=edit.primitives,
            retarget=result,
            progress=_stage_progress(progress, "edit"),
            cues=cues,
        )
    report.set("edit", edited.report)
    return edited.motion


def _execute_stage(
    tmp: Path, motion: RobotMotion, options: ExecuteOptions, report: Report, progress: Progress | None
) -> None:
    from harmon.execute import execute_motion

    with report.stage("execute"):
        executed = execute_motion(
            motion,
            tmp,
            rate=options.rate,
            sim=options.sim,
            backend=options.backend,
            progress=_stage_progress(progress, "execute"),
        )
    report.set("execute", executed.report)


def generate(
    text: str,
    out: Path,
    *,
    generator: str = "composer",
    robot: str = "gr1t1",
    seed: int = 0,
    duration: float | None = None,
    render: bool = True,
    generator_options: dict[str, Any] | None = None,
    edit: EditOptions | None = None,
    execute: ExecuteOptions | None = None,
    progress: Progress | None = None,
) -> RunResult:
    """Language to robot motion: generate, fit, retarget, edit, (render), (execute); writes ``out``."""
    from harmon.motion.generators import get_generator

    edit = edit or EditOptions()
    edit.check()
    report = Report()
    spec = load_robot(robot).spec
    backend = get_generator(generator, **(generator_options or {}))
    with report.stage("generate"):
        generated = backend.generate(text, duration=duration, seed=seed)
    human = replace(generated.human, text=text, source=generated.human.source or f"generator:{generator}")
    report.set("text", text)
    report.set("generator", generator)
    report.set("seed", seed)
    report.set("robot", spec.name)
    report.set("robot_spec", spec_reference(spec))
    with atomic_output_dir(out) as tmp:
        result = _retarget_stage(human, robot, report, progress)
        motion = _edit_stage(tmp, result, text, edit, report, progress, generated.cues)
        files = _write_core(tmp, motion, human)
        plan = {
            "text": text,
            "generator": generator,
            "plan": generated.plan,
            "unparsed": list(generated.unparsed),
            "notes": list(generated.notes),  # what was capped, which fallback was taken
        }
        (tmp / "plan.json").write_text(json.dumps(plan, indent=2) + "\n")
        files["plan"] = tmp / "plan.json"
        if render:
            files.update(_render_stage(tmp, motion, report, progress, plan=generated.plan))
        if execute is not None:
            _execute_stage(tmp, motion, execute, report, progress)
            files["execute"] = tmp / "execute"
        report.write(tmp / "report.json")
    return RunResult(out=Path(out), motion=motion, human=human, report=report.to_dict(), files=_moved(files, out))
