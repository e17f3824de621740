"""One forward-kinematics pass over a robot motion: every keypoint frame, plus derived headings.

Signals and contract checks read the same ``MotionKinematics`` so a motion is swept once.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from harmon.motion.rotations import matrix_heading
from harmon.robots import RobotModel, load_robot
from harmon.types import RobotMotion


def yaw_of(rot: np.ndarray) -> np.ndarray:
    """(...,) [rad] heading of a frame's x axis projected on the floor, from rotations (..., 3, 3)."""
    return matrix_heading(rot)


def rot_z(angle: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations about world z by ``angle`` (...,) [rad]."""
    c, s = np.cos(angle), np.sin(angle)
    out = np.zeros((*np.shape(angle), 3, 3))
    out[..., 0, 0], out[..., 0, 1] = c, -s
    out[..., 1, 0], out[..., 1, 1] = s, c
    out[..., 2, 2] = 1.0
    return out


@dataclass(frozen=True)
class MotionKinematics:
    """World placements of a robot's keypoint frames over a motion.

    ``rotation`` is corrected by the robot's neutral pose, so that at zero joint angles with an
    identity root every keypoint frame's x axis is the robot's forward and z its up;
    ``frame_rotation`` is the URDF frame's own rotation.
    """

    motion: RobotMotion
    robot: RobotModel
    keypoints: tuple[str, ...]  # keypoint names, the order of ``pos`` and ``rot``
    pos: np.ndarray  # (T, K, 3) [m] world positions of the keypoint frames
    rot: np.ndarray  # (T, K, 3, 3) world rotations of the keypoint frames
    neutral: np.ndarray  # (K, 3, 3) the frames' world rotations at zero joints and identity root

    @classmethod
    def of(cls, motion: RobotMotion, robot: RobotModel | None = None) -> MotionKinematics:
        robot = robot or load_robot(motion.robot)
        names = tuple(robot.spec.keypoints)
        frames = [robot.spec.keypoints[k] for k in names]
        pos, rot = robot.motion_frames(motion, frames)
        return cls(motion, robot, names, pos, rot, _neutral_rotations(robot, frames))

    def index(self, keypoint: str) -> int:
        return self.keypoints.index(keypoint)

    def position(self, keypoint: str) -> np.ndarray:
        """(T, 3) [m] world position of a keypoint."""
        return self.pos[:, self.index(keypoint)]

    def frame_rotation(self, keypoint: str) -> np.ndarray:
        """(T, 3, 3) world rotation of a keypoint's URDF frame."""
        return self.rot[:, self.index(keypoint)]

    def rotation(self, keypoint: str) -> np.ndarray:
        """(T, 3, 3) world rotation of a keypoint relative to its neutral orientation (x forward, z up)."""
        k = self.index(keypoint)
        return self.rot[:, k] @ self.neutral[k].T

    @cached_property
    def pelvis_yaw(self) -> np.ndarray:
        """(T,) [rad] unwrapped heading of the pelvis."""
        return np.unwrap(yaw_of(self.rotation("pelvis")))

    @cached_property
    def body_pos(self) -> np.ndarray:
        """(T, K, 3) [m] keypoints in the body frame: origin the pelvis on the floor, x its heading."""
        origin = self.position("pelvis").copy()
        origin[:, 2] = 0.0
        to_body = rot_z(-self.pelvis_yaw)  # (T, 3, 3)
        return np.einsum("tij,tkj->tki", to_body, self.pos - origin[:, None])


def _neutral_rotations(robot: RobotModel, frames: list[str]) -> np.ndarray:
    """(F, 3, 3) world rotations of ``frames`` at zero joint angles and identity root."""
    q = robot.to_q(np.zeros(3), np.array([1.0, 0.0, 0.0, 0.0]), robot.neutral_joint_pos())
    _, rot = robot.frame_placements(q[None], frames)
    return rot[0]
