"""The robot's keypoints at its T pose, matched to SMPL joint names."""

from __future__ import annotations

import numpy as np

from harmon.robots.model import RobotModel


def t_pose_keypoints(robot: RobotModel) -> dict[str, np.ndarray]:
    """SMPL joint -> (3,) [m] position of its robot frame at the T pose, pelvis at the origin."""
    names = list(robot.spec.retarget_frames)
    frames = [robot.spec.retarget_frames[n] for n in names]
    q = robot.to_q(np.zeros(3), np.array([1.0, 0.0, 0.0, 0.0]), robot.t_pose_joint_pos())
    pos, _ = robot.frame_placements(q, frames)
    return {n: pos[0, k] for k, n in enumerate(names)}
