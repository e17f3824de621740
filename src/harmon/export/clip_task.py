"""One clip of a dataset export, written by a worker: the unit of work of every executor.

``export_one`` is a plain top-level function of picklable values (``harmon.batch.executor``), so a
serial export, local processes and Ray workers run the same code. A worker loads the robot from
the task's reference (``RobotModel.reference``: a built-in name or a spec file) once per process
(``harmon.batch.executor.worker_robot``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from harmon.batch.executor import worker_robot
from harmon.export.base import ClipFiles


@dataclass(frozen=True)
class ClipTask:
    name: str  # the clip's name in the export
    motion: str  # absolute path of the motion file
    out: str  # absolute path of the export folder being written
    format: str  # a name in harmon.export.formats.FORMATS
    fps: float | None  # [Hz] requested rate (None: the format's)
    robot: str  # RobotModel.reference: a built-in robot name or the spec file's absolute path


@dataclass(frozen=True)
class ClipOutcome:
    name: str
    motion: str
    clip: ClipFiles | None  # None when it failed
    error: str | None = None
    seconds: float = 0.0  # [s] spent by the worker

    @property
    def done(self) -> bool:
        return self.clip is not None


def export_one(task: ClipTask) -> ClipOutcome:
    """Export one clip; an error becomes a failed outcome with its reason (the dataset goes on)."""
    from harmon.errors import HarmonError
    from harmon.export.api import write_clip
    from harmon.export.formats import FORMATS
    from harmon.io.motion_file import load_robot_motion

    start = time.perf_counter()
    try:
        robot = worker_robot(task.robot)
        motion = load_robot_motion(task.motion)
        clip = write_clip(FORMATS.load(task.format), motion, robot, task.fps, Path(task.out), task.name)
    except HarmonError as exc:
        return ClipOutcome(task.name, task.motion, None, str(exc), time.perf_counter() - start)
    except Exception as exc:  # a bug or a file nobody foresaw: this clip only
        return ClipOutcome(task.name, task.motion, None, f"{type(exc).__name__}: {exc}", time.perf_counter() - start)
    return ClipOutcome(task.name, task.motion, clip, seconds=time.perf_counter() - start)


__all__ = ["ClipOutcome", "ClipTask", "export_one"]
