"""``protomotions``: a ProtoMotions ``.motion`` file, the ``torch.save`` of a ``RobotState`` dict that
ProtoMotions' ``MotionLib`` loads (``RobotState.from_dict``).

Keys (float32 torch tensors unless said):

- ``dof_pos``, ``dof_vel`` (T, J) [rad], [rad/s]: every hinge joint in MuJoCo's model order (the
  order of the robot's MJCF that ProtoMotions reads);
- ``rigid_body_pos`` (T, B, 3) [m]; ``rigid_body_rot`` (T, B, 4) quaternions **x y z w** (ProtoMotions'
  common state is scalar-last); ``rigid_body_vel``, ``rigid_body_ang_vel`` (T, B, 3) [m/s], [rad/s]:
  world frame, of each body frame's origin; bodies in MuJoCo's model order, root first, links fixed
  to their parent merged into it;
- ``rigid_body_contacts`` (T, B) bool: the feet touching the floor (``harmon.export.contacts``);
- ``fps`` (int, or float when the rate is not whole) [Hz].

Needs torch (``pip install torch``) to write the tensors; the file holds nothing else, so any
ProtoMotions version loads it without Harmon.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from harmon.errors import MissingDependencyError
from harmon.export.base import ClipFiles, Exporter, relative
from harmon.export.contacts import carrying_body, foot_contacts
from harmon.export.kinematics import body_layout
from harmon.export.resample import resample
from harmon.export.trajectory import Trajectory, build_trajectory
from harmon.geometry import wxyz_to_xyzw
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion


def _torch() -> Any:
    try:
        import torch
    except ImportError:
        raise MissingDependencyError("--format protomotions", "torch: pip install torch") from None
    return torch


def contact_table(robot: RobotModel, motion: RobotMotion, traj: Trajectory) -> np.ndarray:
    """(T, B) bool: the bodies carrying the feet, while each foot touches the floor."""
    table = np.zeros((traj.num_frames, len(traj.body_names)), dtype=bool)
    for link, touching in foot_contacts(robot, motion).items():
        table[:, traj.body_names.index(carrying_body(robot, link, traj.body_names))] |= touching
    return table


def motion_dict(robot: RobotModel, motion: RobotMotion, fps: float) -> dict[str, Any]:
    """The ``.motion`` content of ``motion`` at ``fps`` [Hz] (see the module docstring)."""
    torch = _torch()
    traj = build_trajectory(motion, robot, fps)

    def tensor(values: np.ndarray) -> Any:
        return torch.from_numpy(np.ascontiguousarray(values, dtype=np.float32))

    return {
        "dof_pos": tensor(traj.joint_pos),
        "dof_vel": tensor(traj.joint_vel),
        "rigid_body_pos": tensor(traj.body_pos),
        "rigid_body_rot": tensor(wxyz_to_xyzw(traj.body_quat)),
        "rigid_body_vel": tensor(traj.body_lin_vel),
        "rigid_body_ang_vel": tensor(traj.body_ang_vel),
        "rigid_body_contacts": torch.from_numpy(contact_table(robot, resample(motion, fps), traj)),
        "fps": int(round(fps)) if float(fps).is_integer() else float(fps),
    }


class ProtoMotionsExporter(Exporter):
    name: ClassVar[str] = "protomotions"
    suffix: ClassVar[str] = ".motion"

    def check(self, robot: RobotModel) -> None:
        _torch()

    def layout(self, robot: RobotModel) -> dict[str, Any]:
        return body_layout(robot, "xyzw")

    def write_clip(self, motion: RobotMotion, robot: RobotModel, fps: float, out: Path, name: str) -> ClipFiles:
        data = motion_dict(robot, motion, fps)
        path = out / f"{name}{self.suffix}"
        _torch().save(data, path)
        return ClipFiles(name, relative([path], out), int(data["dof_pos"].shape[0]), float(fps))


PROTOMOTIONS = ProtoMotionsExporter()

__all__ = ["PROTOMOTIONS", "ProtoMotionsExporter", "contact_table", "motion_dict"]
