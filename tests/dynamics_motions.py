"""Robot motions with known dynamics, built joint by joint: standing, on one leg, falling, pushed."""

from __future__ import annotations

import numpy as np

from harmon.robots.soles import lowest_point
from harmon.types import RobotMotion

FPS = 30.0
GRAVITY = 9.81
LIFTED = {"right_hip_pitch_joint": -0.5, "right_knee_pitch_joint": 1.0, "right_ankle_pitch_joint": -0.5}


def floor_height(robot, joint_pos: np.ndarray) -> float:
    """[m] pelvis height that puts the lower sole of the pose ``joint_pos`` (J,) on the floor."""
    q = robot.to_q(np.zeros(3), np.array([1.0, 0.0, 0.0, 0.0]), joint_pos)
    feet = list(robot.spec.foot_frames)
    pos, rot = robot.frame_placements(q, feet)
    return -min(float(lowest_point(robot, f, pos[:, k], rot[:, k])[0]) for k, f in enumerate(feet))


def pose(robot, **angles: float) -> np.ndarray:
    """(J,) the zero pose with the named joints at ``angles`` [rad]."""
    joint_pos = robot.neutral_joint_pos()
    for name, value in angles.items():
        joint_pos[robot.index(name)] = value
    return joint_pos


def held(robot, joint_pos: np.ndarray, frames: int = 45, root: np.ndarray | None = None) -> RobotMotion:
    """The pose ``joint_pos`` (J,) held still with its lower sole on the floor (or the pelvis at ``root``)."""
    base = np.array([0.0, 0.0, floor_height(robot, joint_pos)]) if root is None else root
    return robot.make_motion(
        FPS,
        np.repeat(joint_pos[None], frames, axis=0),
        np.repeat(base[None], frames, axis=0),
        np.tile([1.0, 0.0, 0.0, 0.0], (frames, 1)),
    )


def moving(robot, joint_pos: np.ndarray, root: np.ndarray) -> RobotMotion:
    """The pose ``joint_pos`` (J,) carried rigidly along the pelvis path ``root`` (T, 3) [m]."""
    frames = len(root)
    return robot.make_motion(
        FPS, np.repeat(joint_pos[None], frames, axis=0), root, np.tile([1.0, 0.0, 0.0, 0.0], (frames, 1))
    )


def fall(robot, seconds: float = 0.5, start: float = 2.0, accel_x: float = 0.0) -> RobotMotion:
    """The zero pose in the air from ``start`` [m] up: falling freely, pushed at ``accel_x`` [m/s^2]."""
    t = np.arange(int(round(seconds * FPS)) + 1) / FPS
    root = np.column_stack([0.5 * accel_x * t * t, np.zeros_like(t), start + 1.0 * t - 0.5 * GRAVITY * t * t])
    return moving(robot, robot.neutral_joint_pos(), root)


__all__ = ["FPS", "LIFTED", "fall", "floor_height", "held", "moving", "pose"]
