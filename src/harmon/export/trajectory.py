"""``Trajectory``: one clip as every trainer format reads it, computed once per clip.

A Harmon motion is resampled to the export rate (``resample``), its joints put in MuJoCo's model
order, its velocities taken by finite differences on the group (``velocity``: joints and the root
position by central differences, the root rotation on SO(3)), and the body poses and velocities
computed by MuJoCo's forward kinematics from those configurations and velocities
(``kinematics``). Body velocities are therefore exactly the velocities of the joint-space
trajectory the file describes, as a simulator replaying it reports them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.export.kinematics import KinematicModel, kinematic_model
from harmon.export.resample import resample
from harmon.export.velocity import angular_velocity, vector_rate
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion


@dataclass(frozen=True)
class Trajectory:
    """One clip at the export rate; world frame z up, quaternions wxyz, joints in MuJoCo model order."""

    fps: float  # [Hz]
    joint_names: tuple[str, ...]  # (J,) MuJoCo model order
    joint_pos: np.ndarray  # (T, J) [rad]
    joint_vel: np.ndarray  # (T, J) [rad/s]
    root_pos: np.ndarray  # (T, 3) [m] root link origin
    root_quat: np.ndarray  # (T, 4) wxyz, continuous
    root_lin_vel: np.ndarray  # (T, 3) [m/s] world frame
    root_ang_vel: np.ndarray  # (T, 3) [rad/s] world frame
    body_names: tuple[str, ...]  # (B,) MuJoCo model order, the root first
    body_pos: np.ndarray  # (T, B, 3) [m]
    body_quat: np.ndarray  # (T, B, 4) wxyz, continuous
    body_lin_vel: np.ndarray  # (T, B, 3) [m/s] world frame, of each body frame's origin
    body_ang_vel: np.ndarray  # (T, B, 3) [rad/s] world frame
    qpos: np.ndarray  # (T, 7 + J) MuJoCo configuration: root position, root wxyz, joints
    qvel: np.ndarray  # (T, 6 + J) MuJoCo velocity: root linear (world), angular (root frame), joints

    @property
    def num_frames(self) -> int:
        return int(self.joint_pos.shape[0])

    def joint_columns(self, names: tuple[str, ...] | list[str]) -> np.ndarray:
        """Column of each joint ``names`` in ``joint_names``."""
        return np.array([self.joint_names.index(n) for n in names], dtype=int)

    def body_rows(self, names: tuple[str, ...] | list[str]) -> np.ndarray:
        """Index of each body ``names`` in ``body_names``."""
        return np.array([self.body_names.index(n) for n in names], dtype=int)


def build_trajectory(motion: RobotMotion, robot: RobotModel, fps: float, *, merge_fixed: bool = True) -> Trajectory:
    """``motion`` at ``fps`` [Hz] with velocities and body states (see the module docstring)."""
    model = kinematic_model(robot, merge_fixed=merge_fixed)
    clip = resample(motion, fps)
    joint_pos = clip.joint_pos[:, [clip.joint_index(n) for n in model.joint_names]]
    joint_vel = vector_rate(joint_pos, fps)
    lin_vel = vector_rate(clip.root_pos, fps)
    ang_vel = angular_velocity(clip.root_quat, fps)
    qpos = model.qpos(clip.root_pos, clip.root_quat, joint_pos)
    qvel = model.qvel(clip.root_quat, lin_vel, ang_vel, joint_vel)
    bodies = model.body_states(qpos, qvel)
    return Trajectory(
        fps=float(fps),
        joint_names=model.joint_names,
        joint_pos=joint_pos,
        joint_vel=joint_vel,
        root_pos=clip.root_pos,
        root_quat=clip.root_quat,
        root_lin_vel=lin_vel,
        root_ang_vel=ang_vel,
        body_names=model.body_names,
        body_pos=bodies.pos,
        body_quat=bodies.quat,
        body_lin_vel=bodies.lin_vel,
        body_ang_vel=bodies.ang_vel,
        qpos=qpos[:, _qpos_order(model)],
        qvel=qvel[:, _qvel_order(model)],
    )


def _qpos_order(model: KinematicModel) -> np.ndarray:
    """qpos columns as root position, root quaternion, then joints in ``joint_names`` order."""
    return np.concatenate([np.arange(model.root_qpos, model.root_qpos + 7), model.qpos_adr])


def _qvel_order(model: KinematicModel) -> np.ndarray:
    return np.concatenate([np.arange(model.root_dof, model.root_dof + 6), model.dof_adr])


__all__ = ["Trajectory", "build_trajectory"]
