"""The one place Harmon's stages meet: text -> human motion -> robot -> edit -> render -> export.

Commands call these functions; every option is checked before the first stage runs, and each
function writes its outputs through a temporary folder that replaces ``out`` only when everything
succeeded. Besides the outputs: ``report.json`` (what happened, how long, how well, and the notes)
and ``config.json`` (the resolved options). ``RunResult.notes`` are one line each: what was capped,
what was not understood, which fallback was taken.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from harmon.agents.ask import HeldRecorder
from harmon.cues import MotionCues
from harmon.dynamics import DynamicsConfig
from harmon.edit.config import EditConfig
from harmon.errors import InputError
from harmon.execute.config import ExecuteConfig
from harmon.io.atomic import atomic_output_dir
from harmon.io.config import write_config
from harmon.io.motion_file import save_robot_motion
from harmon.io.report import Report
from harmon.limits import MAX_DURATION_S
from harmon.motion.generators.base import MotionGenerator, fitted_to, read_with
from harmon.motion.generators.config import generator_config
from harmon.retarget import RetargetResult, retarget
from harmon.robots import RobotModel
from harmon.types import HumanMotion, RobotMotion, SmplParams

log = logging.getLogger(__name__)

Progress = Callable[[str, int, int], None]  # (stage, done, total)
MAX_SHOWN = 6  # phrases listed in the "not understood" note


@dataclass(frozen=True)
class RunResult:
    """What a pipeline run produced."""

    out: Path
    motion: RobotMotion
    human: HumanMotion
    report: dict[str, Any]
    files: dict[str, Path] = field(default_factory=dict)
    notes: tuple[str, ...] = ()  # one line each, also in report.json


EditOptions = EditConfig  # the names of earlier releases
ExecuteOptions = ExecuteConfig


def _stage_progress(progress: Progress | None, stage: str) -> Callable[[int, int], None] | None:
    if progress is None:
        return None
    return lambda done, total: progress(stage, done, total)


def _write_core(
    tmp: Path,
    motion: RobotMotion,
    human: HumanMotion,
    robot: RobotModel,
    report: Report,
    touching: dict[str, np.ndarray],
) -> dict[str, Path]:
    """motion.npz and human_motion.npy, and the quality of what was written (``_quality_stage``)."""
    files = {"motion": save_robot_motion(motion, tmp / "motion.npz", robot.record)}
    files["human_motion"] = tmp / "human_motion.npy"
    np.save(files["human_motion"], human.joints.astype(np.float32))
    _quality_stage(files, robot, report, touching)
    return files


def _quality_stage(files: dict[str, Path], robot: RobotModel, report: Report, touching: dict[str, np.ndarray]) -> None:
    """The quality of ``motion.npz`` as written, beside its ``human_motion.npy``, the contacts the
    description asks for (``touching``, as report.json records them) not counted as collisions, the
    checks the dynamics filter's record waives shown, not judged: what ``harmon check`` says of the
    motion the user gets (after editing, not before)."""
    from harmon.io.motion_file import load_robot_motion
    from harmon.quality import assess, human_beside
    from harmon.quality.waivers import waived_by_dynamics
    from harmon.robots.saved import SavedMotion

    waived = waived_by_dynamics(report.sections.get("retarget", {}).get("dynamics"))
    with report.stage("quality"):
        saved = SavedMotion(files["motion"], load_robot_motion(files["motion"]), robot)
        quality = assess(saved.motion, human_beside(saved), robot=robot, touching=touching, waived=waived)
    report.set("quality", quality.as_dict())


def _moved(files: dict[str, Path], tmp: Path, out: Path) -> dict[str, Path]:
    """Paths of files written in the temporary folder, once it became ``out``."""
    return {k: Path(out) / p.relative_to(tmp) for k, p in files.items()}


def _retarget_stage(
    human: HumanMotion,
    model: RobotModel,
    report: Report,
    progress: Progress | None,
    smpl_model: Path | None = None,
    cues: MotionCues | None = None,
    dynamics: DynamicsConfig | None = None,
) -> RetargetResult:
    """Retargeting and the dynamics filter (unless ``dynamics`` turns it off); the body contacts
    ``cues`` asks for may touch."""
    contacts = cues.contacts if cues is not None else ()
    with report.stage("retarget"):
        fit = None
        if smpl_model is not None and human.smpl is not None:
            from harmon.retarget.smpl_fit import fit_smpl_motion

            fit = fit_smpl_motion(human, smpl_model, model)
        result = retarget(human, model, fit=fit, progress=_stage_progress(progress, "retarget"), contacts=contacts)
    dynamics = dynamics or DynamicsConfig()
    if dynamics.enabled:
        from harmon.dynamics import filter_result

        with report.stage("dynamics"):
            result = filter_result(result, model, dynamics)
    report.set("frames", result.motion.num_frames)
    report.set("fps", result.motion.fps)
    report.set("retarget", result.report)
    return result


def _prewarm_renderers(robot: RobotModel) -> None:
    """The render threads set up their GL contexts while retargeting and editing run on the other core."""
    from harmon.render.pool import shared_pool
    from harmon.render.scene import DEFAULT_SIZE

    shared_pool(robot, DEFAULT_SIZE).prewarm()


def _render_stage(
    tmp: Path,
    motion: RobotMotion,
    robot: RobotModel,
    report: Report,
    progress: Progress | None,
    plan: dict[str, Any] | None = None,
) -> dict[str, Path]:
    from harmon.render import render_motion

    with report.stage("render"):  # the sampled frames go to the plan's actions
        rendered = render_motion(motion, tmp, robot=robot, progress=_stage_progress(progress, "render"), plan=plan)
    report.set("render", rendered.summary())
    files = {"frames": rendered.grid}
    if rendered.video is not None:
        files["video"] = rendered.video
    return files


def _set_robot(report: Report, robot: RobotModel) -> None:
    """Which robot made the run: its name, its spec file (a user's robot) and its content hash."""
    report.set("robot", robot.spec.name)
    report.set("robot_spec", robot.record.spec or None)
    report.set("robot_hash", robot.identity)


def _finish(tmp: Path, report: Report, command: str, options: dict[str, Any], notes: list[str]) -> dict[str, Path]:
    """report.json (with the notes) and config.json."""
    report.set("notes", list(notes))
    for note in notes:
        log.info("note: %s", note)
    return {"report": report.write(tmp / "report.json"), "config": write_config(tmp, command, options)}


def retarget_file(
    path: Path,
    out: Path,
    *,
    robot: RobotModel,
    format: str = "auto",
    sample: int | None = None,
    smpl_model: Path | None = None,
    bvh_map: Path | None = None,
    fps: float | None = None,
    progress: Progress | None = None,
    force: bool = False,
    dynamics: DynamicsConfig | None = None,
) -> RunResult:
    """Import a human motion file and retarget it onto ``robot`` (then the dynamics filter, unless
    ``dynamics`` turns it off); writes motion.npz, report.json."""
    from harmon.motion import load_motion

    dynamics = dynamics or DynamicsConfig()
    options: dict[str, Any] = {"source": path, "robot": robot.reference, "format": format, "sample": sample}
    options.update(smpl_model=smpl_model, bvh_map=bvh_map, dynamics=dynamics)
    report = Report()
    with report.stage("import"):
        human = load_motion(path, format=format, sample=sample, smpl_model=smpl_model, bvh_map=bvh_map, fps=fps)
    result = _retarget_stage(human, robot, report, progress, smpl_model=smpl_model, dynamics=dynamics)
    notes = list(result.notes)
    report.set("source", str(path))
    _set_robot(report, robot)
    with atomic_output_dir(out, force=force) as tmp:
        files = _write_core(tmp, result.motion, human, robot, report, result.targets.touching)
        options.update(fps=fps, ik=result.report.get("ik_config"))
        files.update(_finish(tmp, report, "retarget", options, notes))
    return RunResult(Path(out), result.motion, human, report.to_dict(), _moved(files, tmp, Path(out)), tuple(notes))


def _trimmed(human: HumanMotion, frames: int) -> HumanMotion:
    smpl = human.smpl
    if smpl is not None:
        smpl = SmplParams(poses=smpl.poses[:frames], trans=smpl.trans[:frames], betas=smpl.betas)
    return replace(human, joints=human.joints[:frames], smpl=smpl)


def _within_limits(human: HumanMotion, generator: str) -> tuple[HumanMotion, list[str]]:
    """The motion cut to the longest motion Harmon makes, with a note when it was longer."""
    if human.duration <= MAX_DURATION_S + 1e-9:
        return human, []
    frames = int(np.floor(MAX_DURATION_S * human.fps + 1e-9)) + 1
    note = f"the {generator} motion lasts {human.duration:.1f} s; it is cut to the {MAX_DURATION_S:g} s maximum"
    return _trimmed(human, frames), [note]


def _generator_notes(generated: Any) -> list[str]:
    """The generator's own notes (caps, fallbacks) and what it did not understand."""
    notes = [str(n) for n in generated.notes]
    unparsed = [str(p) for p in generated.unparsed]
    if unparsed:
        shown = ", ".join(repr(p) for p in unparsed[:MAX_SHOWN])
        more = f" and {len(unparsed) - MAX_SHOWN} more" if len(unparsed) > MAX_SHOWN else ""
        notes.append(f"not understood (left out of the motion): {shown}{more}")
    return notes


def _edit_stage(
    tmp: Path,
    result: RetargetResult,
    robot: RobotModel,
    text: str,
    edit: EditOptions,
    report: Report,
    progress: Progress | None,
    cues: MotionCues | None = None,
) -> tuple[RobotMotion, list[str]]:
    if edit.mode == "none":
        report.set("edit", {"mode": "none"})
        return result.motion, []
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
            robot=robot,
            progress=_stage_progress(progress, "edit"),
            cues=cues,
        )
    report.set("edit", edited.report)
    return edited.motion, list(edited.notes)


def _execute_stage(
    tmp: Path,
    motion: RobotMotion,
    robot: RobotModel,
    options: ExecuteConfig,
    report: Report,
    progress: Progress | None,
) -> Path:
    from harmon.execute import execute_motion
    from harmon.execute.simulate import SimConfig

    with report.stage("execute"):
        executed = execute_motion(
            motion,
            tmp,
            robot=robot,
            rate=options.rate,
            sim=options.sim,
            backend=options.backend,
            video=options.video,
            progress=progress,  # execute_motion reports its own stage name
            sim_config=SimConfig(base=options.sim_base),
        )
    report.set("execute", executed.report)
    return tmp / executed.out_dir.name


def _tell(notify: Callable[[str], None] | None, notes: list[str]) -> None:
    if notify is not None:
        for note in notes:
            notify(note)


def _write_plan(tmp: Path, text: str, generator: str, generated: Any) -> Path:
    plan = {
        "text": text,
        "generator": generator,
        "plan": generated.plan,
        "unparsed": list(generated.unparsed),
        "notes": list(generated.notes),  # what was capped, which fallback was taken
    }
    path = tmp / "plan.json"
    path.write_text(json.dumps(plan, indent=2) + "\n")
    return path


def _generator_for(
    given: MotionGenerator | None, config: Any, robot: RobotModel, edit: EditConfig, progress: Progress | None
) -> tuple[MotionGenerator, HeldRecorder]:
    """The generator (``given``, else made from ``config``) making its motions for ``robot`` and, when
    ``--llm`` names a model (or a replay of one), with that model reading the description; the
    recorder holding that exchange (empty offline)."""
    from harmon.agents.backend import LlmOptions, backend_kind, make_backend
    from harmon.motion.generators import make_generator

    backend = fitted_to(given or make_generator(config, _stage_progress(progress, "generate")), robot)
    held = HeldRecorder(None, backend=edit.llm)
    if backend_kind(edit.llm)[0] == "offline":
        return backend, held
    return read_with(backend, make_backend(LlmOptions(llm=edit.llm, base_url=edit.base_url)), held), held


def _checked(text: str, generator: str, edit: EditConfig, execute: ExecuteConfig | None) -> None:
    """Every option checked before the first stage runs."""
    edit.check()
    if execute is not None:
        from harmon.execute.stage import check_options

        check_options(execute.backend, execute.rate)
    if generator != "file" and not text.strip():  # only a motion file brings its own description
        raise InputError("TEXT", "the description is empty")


def _generated_human(
    backend: MotionGenerator,
    text: str,
    generator: str,
    duration: float | None,
    seed: int,
    edit: EditConfig,
    report: Report,
) -> tuple[Any, HumanMotion, list[str]]:
    """The generator's output, its human motion within Harmon's limits and named, and their notes."""
    with report.stage("generate"):
        generated = backend.generate(text, duration=duration, seed=seed)
    human, notes = _within_limits(generated.human, generator)
    human = replace(human, text=text or human.text, source=human.source or f"generator:{generator}")
    notes += _generator_notes(generated)
    if edit.mode != "none" and not human.text.strip():
        raise InputError("TEXT", "the description is empty; editing needs one (or pass --mode none)")
    return generated, human, notes


def generate(
    text: str,
    out: Path,
    *,
    generator: str = "composer",
    robot: RobotModel,
    seed: int = 0,
    duration: float | None = None,
    render: bool = True,
    generator_options: Any = None,
    motion_generator: MotionGenerator | None = None,
    edit: EditConfig | None = None,
    execute: ExecuteConfig | None = None,
    progress: Progress | None = None,
    force: bool = False,
    notify: Callable[[str], None] | None = None,
    dynamics: DynamicsConfig | None = None,
) -> RunResult:
    """Language to robot motion: generate, fit, retarget (and the dynamics filter), edit, (render),
    (execute); writes ``out``.

    ``notify(note)`` is called with each note as soon as it is known (also in ``RunResult.notes``
    and report.json). ``generator_options``: the generator's config (a ``LibraryConfig``, ...) or
    its options by name (``{"library": PATH}``; one it does not take is refused).
    ``motion_generator``: the generator already built from that config (one model, many texts).
    """
    edit = edit or EditConfig()
    dynamics = dynamics or DynamicsConfig()
    config = generator_config(generator, generator_options)
    options: dict[str, Any] = dict(text=text, generator=generator, generator_options=config)
    options.update(robot=robot.reference, seed=seed, duration=duration, render=render, edit=edit, execute=execute)
    options["dynamics"] = dynamics
    _checked(text, generator, edit, execute)
    backend, held = _generator_for(motion_generator, config, robot, edit, progress)
    report = Report()
    generated, human, notes = _generated_human(backend, text, generator, duration, seed, edit, report)
    _tell(notify, notes)
    for key, value in (("text", text), ("generator", generator), ("seed", seed)):
        report.set(key, value)
    _set_robot(report, robot)
    if render:
        _prewarm_renderers(robot)
    with atomic_output_dir(out, force=force) as tmp:
        held.save(tmp / "agents")  # the generator's exchange with a model, beside the editing agents' ones
        result = _retarget_stage(human, robot, report, progress, cues=generated.cues, dynamics=dynamics)
        notes += result.notes
        _tell(notify, list(result.notes))
        motion, edit_notes = _edit_stage(tmp, result, robot, human.text, edit, report, progress, generated.cues)
        _tell(notify, edit_notes)
        files = _write_core(tmp, motion, human, robot, report, result.targets.touching)
        files["plan"] = _write_plan(tmp, text, generator, generated)
        if render:
            files.update(_render_stage(tmp, motion, robot, report, progress, plan=generated.plan))
        if execute is not None:
            files["execute"] = _execute_stage(tmp, motion, robot, execute, report, progress)
        options["ik"] = result.report.get("ik_config")
        files.update(_finish(tmp, report, "generate", options, notes + edit_notes))
    return RunResult(Path(out), motion, human, report.to_dict(), _moved(files, tmp, Path(out)), (*notes, *edit_notes))
