"""``gmr``: the GMR-style pickle that ``harmon execute`` writes as ``execute/motion.pkl``, per clip.

The keys and conventions are those of ``harmon.execute.exporters.gmr_pickle`` (``fps``, ``root_pos``,
``root_rot`` **x y z w**, ``dof_pos`` in the robot model's joint order, ``local_body_pos`` and
``link_body_list``); the rate is the motion's own unless ``--fps`` asks for another.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

from harmon.execute.exporters.gmr_pickle import link_names, write_gmr_pickle
from harmon.export.base import ClipFiles, Exporter, relative
from harmon.export.resample import resample
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion


class GmrExporter(Exporter):
    name: ClassVar[str] = "gmr"
    suffix: ClassVar[str] = ".pkl"

    def layout(self, robot: RobotModel) -> dict[str, Any]:
        return {
            "joint_names": list(robot.joint_names),
            "body_names": link_names(robot),
            "quaternion": "xyzw",
            "frame": "world, z up; local_body_pos in the root link frame",
        }

    def write_clip(self, motion: RobotMotion, robot: RobotModel, fps: float, out: Path, name: str) -> ClipFiles:
        clip = resample(motion, fps)
        path = write_gmr_pickle(robot, clip, out / f"{name}{self.suffix}")
        return ClipFiles(name, relative([path], out), clip.num_frames, clip.fps)


GMR = GmrExporter()

__all__ = ["GMR", "GmrExporter"]
