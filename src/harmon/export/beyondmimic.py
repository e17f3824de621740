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
from typing import ClassVar

from harmon.export.base import ClipFiles, relative
from harmon.export.plain_csv import CsvExporter
from harmon.robots.model import RobotModel

JOINTS_FILE = "joint_names.txt"


class BeyondMimicExporter(CsvExporter):
    """The plain CSV's rows at 30 fps, with one more digit, and the joint order in a file beside."""

    name: ClassVar[str] = "beyondmimic"
    default_fps: ClassVar[float | None] = 30.0
    number_format: ClassVar[str] = "%.9f"

    def write_extras(self, out: Path, clips: list[ClipFiles], robot: RobotModel, *, dataset: bool) -> tuple[str, ...]:
        path = out / JOINTS_FILE
        path.write_text("".join(f"{n}\n" for n in robot.joint_names))
        return relative([path], out)


BEYONDMIMIC = BeyondMimicExporter()

__all__ = ["BEYONDMIMIC", "JOINTS_FILE", "BeyondMimicExporter"]
