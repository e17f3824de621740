"""``csv``: the plain CSV that ``harmon execute`` writes as ``execute/motion.csv``, per clip.

No header; each row: root position ``x, y, z`` [m], root quaternion ``qx, qy, qz, qw`` (**x y z w**),
then every movable joint [rad] in the robot model's order (``harmon.execute.exporters.motion_csv``).
The rate is the motion's own unless ``--fps`` asks for another; ``manifest.json`` lists the columns.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

from harmon.execute.exporters.motion_csv import write_motion_csv
from harmon.export.base import ClipFiles, Exporter, relative
from harmon.export.resample import resample
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion


class CsvExporter(Exporter):
    name: ClassVar[str] = "csv"
    suffix: ClassVar[str] = ".csv"
    number_format: ClassVar[str] = "%.8f"  # as ``execute/motion.csv``

    def layout(self, robot: RobotModel) -> dict[str, Any]:
        return {
            "columns": ["x", "y", "z", "qx", "qy", "qz", "qw", *robot.joint_names],
            "joint_names": list(robot.joint_names),
            "quaternion": "xyzw",
            "frame": "world, z up; root link origin",
        }

    def write_clip(self, motion: RobotMotion, robot: RobotModel, fps: float, out: Path, name: str) -> ClipFiles:
        clip = resample(motion, fps)
        path = write_motion_csv(robot, clip, out / f"{name}{self.suffix}", self.number_format)
        return ClipFiles(name, relative([path], out), clip.num_frames, clip.fps)


CSV = CsvExporter()

__all__ = ["CSV", "CsvExporter"]
