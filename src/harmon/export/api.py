"""Exporting motions into a trainer's format: the library entry points behind ``harmon export``.

``export_motions`` writes the clips of an :class:`~harmon.export.inputs.ExportInputs` (one motion, or a
batch's) into ``out`` through a temporary folder that replaces ``out`` only when everything
succeeded: one file (or folder) per clip, the format's shared files, ``manifest.json`` and
``config.json``. Everything that can be refused (format, rate, a robot the format cannot describe)
is refused before anything is written. A dataset's clips run as tasks of ``harmon.batch.executor``
(serially, on ``jobs`` processes or on Ray), like a batch retarget.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

from harmon.batch.executor import run_tasks
from harmon.errors import InputError
from harmon.export.base import ClipFiles, Exporter
from harmon.export.clip_task import ClipOutcome, ClipTask, export_one
from harmon.export.config import ExportConfig
from harmon.export.formats import FORMATS
from harmon.export.inputs import ExportInputs
from harmon.export.manifest import manifest, write_manifest
from harmon.io.atomic import atomic_output_dir
from harmon.io.config import plain, write_config
from harmon.io.motion_file import load_robot_motion
from harmon.robots.model import RobotModel
from harmon.robots.saved import check_robot
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

ExportProgress = Callable[[int, int, ClipOutcome], None]  # (clips finished, clips in all, the latest)
SAME_RATE = 1e-9  # [Hz]


@dataclass(frozen=True)
class ExportResult:
    out: Path
    format: str  # the format written (an alias resolved)
    clips: tuple[ClipFiles, ...]  # in input order
    failed: tuple[ClipOutcome, ...]
    skipped: tuple[tuple[str, str], ...]  # batch inputs without a motion to export, and why
    extras: tuple[str, ...]  # files shared by the clips, relative to ``out``
    dataset: bool
    seconds: float  # [s] wall time

    @property
    def frames(self) -> int:
        return sum(c.frames for c in self.clips)


def export_rate(exporter: Exporter, requested: float | None, motion_fps: float) -> float:
    """[Hz] the clip's rate: ``requested``, else the format's, else the motion's own."""
    if exporter.fixed_fps and requested is not None and abs(requested - (exporter.default_fps or 0.0)) > SAME_RATE:
        raise InputError(
            "--fps", f"{exporter.name} clips play at {exporter.default_fps:g} Hz; leave --fps out (got {requested:g})"
        )
    return float(requested or exporter.default_fps or motion_fps)


def check_export(robot: RobotModel, config: ExportConfig) -> Exporter:
    """The exporter of ``config.format`` once the robot and the rate are known to fit it (the config
    checked its own fields when it was made)."""
    exporter = FORMATS.load(config.format)
    exporter.check(robot)
    export_rate(exporter, config.fps, 1.0)
    return exporter


def write_clip(
    exporter: Exporter, motion: RobotMotion, robot: RobotModel, fps: float | None, out: Path, name: str
) -> ClipFiles:
    """Write one clip of ``motion`` into ``out`` at the rate :func:`export_rate` picks."""
    check_robot(motion, robot, name)
    return exporter.write_clip(motion, robot, export_rate(exporter, fps, motion.fps), out, name)


def _dataset_clips(
    inputs: ExportInputs,
    robot: RobotModel,
    config: ExportConfig,
    tmp: Path,
    *,
    jobs: int,
    ray_address: str | None,
    progress: ExportProgress | None,
) -> tuple[list[ClipFiles], tuple[ClipOutcome, ...]]:
    """Every clip of a dataset as an executor task; (clips in input order, failed outcomes)."""
    tasks = [
        ClipTask(c.name, str(c.motion.resolve()), str(tmp.resolve()), config.format, config.fps, robot.reference)
        for c in inputs.clips
    ]
    outcomes: dict[str, ClipOutcome] = {}
    for done, outcome in enumerate(run_tasks(export_one, tasks, jobs=jobs, ray_address=ray_address), 1):
        outcomes[outcome.name] = outcome
        if progress is not None:
            progress(done, len(tasks), outcome)
    ordered = [outcomes[t.name] for t in tasks]
    failed = tuple(o for o in ordered if not o.done)
    if len(failed) == len(ordered):
        raise InputError(failed[0].motion, f"no clip could be exported; the first: {failed[0].error}")
    return [replace(o.clip, source=o.motion) for o in ordered if o.clip is not None], failed


def export_motions(
    inputs: ExportInputs,
    robot: RobotModel,
    config: ExportConfig,
    out: Path | str,
    *,
    force: bool = False,
    jobs: int = 1,
    ray_address: str | None = None,
    progress: ExportProgress | None = None,
) -> ExportResult:
    """Export ``inputs`` for ``robot`` as ``config`` says into ``out`` (see the module docstring)."""
    start = time.perf_counter()
    exporter = check_export(robot, config)
    if inputs.dataset and ray_address is not None:
        from harmon.batch.ray_backend import connect

        connect(ray_address)  # no cluster there: refused before anything is written
    failed: tuple[ClipOutcome, ...] = ()
    with atomic_output_dir(out, force=force) as tmp:
        if inputs.dataset:
            clips, failed = _dataset_clips(
                inputs, robot, config, tmp, jobs=jobs, ray_address=ray_address, progress=progress
            )
        else:
            one = inputs.clips[0]
            clip = write_clip(exporter, load_robot_motion(one.motion), robot, config.fps, tmp, one.name)
            clips = [replace(clip, source=str(one.motion))]
        extras = exporter.write_extras(tmp, clips, robot, dataset=inputs.dataset)
        content = manifest(
            exporter, robot, source=config.source, dataset=inputs.dataset, clips=clips, extras=extras,
            failed=failed, skipped=inputs.skipped,
        )  # fmt: skip
        write_manifest(tmp, content)
        given = {"input": str(Path(inputs.path).resolve()), "robot": robot.reference, **plain(config)}
        write_config(tmp, "export", {**given, "jobs": jobs, "ray": ray_address})
    for outcome in failed:
        log.warning("clip %s was not exported: %s", outcome.name, outcome.error)
    return ExportResult(
        Path(out), exporter.name, tuple(clips), failed, inputs.skipped, extras, inputs.dataset,
        time.perf_counter() - start,
    )  # fmt: skip


__all__ = ["ExportProgress", "ExportResult", "check_export", "export_motions", "export_rate", "write_clip"]
