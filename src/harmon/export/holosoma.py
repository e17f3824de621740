"""``holosoma``: the whole-body-tracking NPZ of holosoma (``holosoma.managers.command.terms.wbt``).

Keys (float64, as holosoma's ``convert_data_format_mj`` writes them from a MuJoCo model):

- ``fps`` (1,) [Hz] (an integer when the rate is whole);
- ``joint_pos`` (T, 7 + J): MuJoCo ``qpos``, the root position [m], the root quaternion w x y z,
  then every hinge joint [rad] in MuJoCo's model order;
- ``joint_vel`` (T, 6 + J): MuJoCo ``qvel``, the root's linear velocity in the world frame [m/s], its
  angular velocity in the root's own frame [rad/s], then the joints [rad/s];
- ``body_pos_w`` (T, B, 3) [m], ``body_quat_w`` (T, B, 4) wxyz, ``body_lin_vel_w``,
  ``body_ang_vel_w`` (T, B, 3): the world body first (at rest), then every URDF link in model order;
- ``joint_names`` (J,) without the free joint, ``body_names`` (B,) with ``world`` first.

holosoma's loader drops the first 7 and 6 columns, and finds every body and joint of its robot by
name, so all URDF links are kept (fixed ones included). Body velocities are those of each body
frame's origin, the velocities holosoma's simulators report for a body.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from harmon.export.base import ClipFiles, Exporter, relative
from harmon.export.kinematics import kinematic_model
from harmon.export.trajectory import Trajectory, build_trajectory
from harmon.io.motion_file import write_npz
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

WORLD = "world"


def _with_world(values: np.ndarray, rest: tuple[float, ...]) -> np.ndarray:
    """(T, 1 + B, D): the world body at ``rest`` before the bodies (T, B, D)."""
    world = np.broadcast_to(np.asarray(rest, dtype=np.float64), (len(values), 1, len(rest)))
    return np.concatenate([world, values], axis=1)


def clip_arrays(traj: Trajectory) -> dict[str, np.ndarray]:
    fps = np.array([round(traj.fps)], dtype=np.int64) if float(traj.fps).is_integer() else np.array([traj.fps])
    return {
        "fps": fps,
        "joint_pos": traj.qpos,
        "joint_vel": traj.qvel,
        "body_pos_w": _with_world(traj.body_pos, (0.0, 0.0, 0.0)),
        "body_quat_w": _with_world(traj.body_quat, (1.0, 0.0, 0.0, 0.0)),
        "body_lin_vel_w": _with_world(traj.body_lin_vel, (0.0, 0.0, 0.0)),
        "body_ang_vel_w": _with_world(traj.body_ang_vel, (0.0, 0.0, 0.0)),
        "joint_names": np.array(traj.joint_names, dtype=str),
        "body_names": np.array((WORLD, *traj.body_names), dtype=str),
    }


class HolosomaExporter(Exporter):
    name: ClassVar[str] = "holosoma"
    default_fps: ClassVar[float | None] = 50.0
    suffix: ClassVar[str] = ".npz"

    def layout(self, robot: RobotModel) -> dict[str, Any]:
        model = kinematic_model(robot, merge_fixed=False)
        return {
            "joint_names": list(model.joint_names),
            "body_names": [WORLD, *model.body_names],
            "quaternion": "wxyz",
            "frame": "world, z up; joint_pos = MuJoCo qpos, joint_vel = MuJoCo qvel (root angular velocity in the root frame)",
        }

    def write_clip(self, motion: RobotMotion, robot: RobotModel, fps: float, out: Path, name: str) -> ClipFiles:
        traj = build_trajectory(motion, robot, fps, merge_fixed=False)
        path = write_npz(out / f"{name}{self.suffix}", **clip_arrays(traj))
        return ClipFiles(name, relative([path], out), traj.num_frames, traj.fps)


HOLOSOMA = HolosomaExporter()

__all__ = ["HOLOSOMA", "WORLD", "HolosomaExporter", "clip_arrays"]
