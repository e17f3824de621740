"""``beyondmimic`` (also ``unitree-csv``): the retargeted-motion CSV of Unitree's datasets, which
BeyondMimic's ``csv_to_npz.py`` (and mjlab's) reads.

One row per frame, no header, comma-separated: root position ``x, y, z`` [m], root quaternion
``qx, qy, qz, qw`` (**x y z w**, scalar last), then every movable joint [rad] in the robot model's
joint order (mimic joints included). 30 fps by default, the rate of Unitree's retargeted LAFAN1
set and the converters' default ``--input_fps``. ``joint_names.txt`` beside the clips names the
joint columns, one per line: the converters take that list as the order of the columns.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from harmon.export.base import ClipFiles, Exporter, relative
from harmon.export.resample import resample
from harmon.geometry import wxyz_to_xyzw
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

JOINTS_FILE = "joint_names.txt"


def csv_rows(motion: RobotMotion, robot: RobotModel) -> np.ndarray:
    """(T, 7 + J) rows: position, xyzw quaternion, joints in the robot model's order."""
    return np.column_stack([motion.root_pos, wxyz_to_xyzw(motion.root_quat), robot.reorder(motion)])


class BeyondMimicExporter(Exporter):
    name: ClassVar[str] = "beyondmimic"
    default_fps: ClassVar[float | None] = 30.0
    suffix: ClassVar[str] = ".csv"

    def layout(self, robot: RobotModel) -> dict[str, Any]:
        return {
            "columns": ["x", "y", "z", "qx", "qy", "qz", "qw", *robot.joint_names],
            "joint_names": list(robot.joint_names),
            "quaternion": "xyzw",
            "frame": "world, z up; root link origin",
        }

    def write_clip(self, motion: RobotMotion, robot: RobotModel, fps: float, out: Path, name: str) -> ClipFiles:
        clip = resample(motion, fps)
        path = out / f"{name}{self.suffix}"
        np.savetxt(path, csv_rows(clip, robot), delimiter=",", fmt="%.9f")
        return ClipFiles(name, relative([path], out), clip.num_frames, clip.fps)

    def write_extras(self, out: Path, clips: list[ClipFiles], robot: RobotModel, *, dataset: bool) -> tuple[str, ...]:
        path = out / JOINTS_FILE
        path.write_text("".join(f"{n}\n" for n in robot.joint_names))
        return relative([path], out)


BEYONDMIMIC = BeyondMimicExporter()

__all__ = ["BEYONDMIMIC", "JOINTS_FILE", "BeyondMimicExporter", "csv_rows"]
