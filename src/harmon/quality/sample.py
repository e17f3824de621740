"""One forward-kinematics pass over a robot motion, shared by every quality metric.

Holds the configurations, the world placements of the robot's retargeting frames and feet, and
the corners of both soles (the sole rectangle of the robot spec, as the IK's floor uses).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from harmon.retarget.floor import sole_corners
from harmon.robots.model import RobotModel
from harmon.types import HumanMotion, RobotMotion


@dataclass(frozen=True)
class MotionSample:
    """A robot motion with its kinematics, and the human it came from when known."""

    motion: RobotMotion
    robot: RobotModel
    human: HumanMotion | None
    q: np.ndarray  # (T, nq) Pinocchio configurations of the full model
    names: tuple[str, ...]  # SMPL joints with a robot frame, the order of ``frame_pos``
    frame_pos: np.ndarray  # (T, K, 3) [m] world positions of the retargeting frames
    corners: np.ndarray  # (T, 2, 4, 3) [m] world corners of the left and right soles

    @classmethod
    def of(cls, motion: RobotMotion, robot: RobotModel, human: HumanMotion | None = None) -> MotionSample:
        names = tuple(robot.spec.retarget_frames)
        feet = list(robot.spec.foot_frames)
        frames = [robot.spec.retarget_frames[n] for n in names]
        q = robot.to_q(motion.root_pos, motion.root_quat, robot.reorder(motion))
        pos, rot = robot.frame_placements(q, [*frames, *feet])
        k = len(frames)
        corners = np.stack([sole_corners(robot, pos[:, k + i], rot[:, k + i]) for i in range(2)], axis=1)
        return cls(motion, robot, human, q, names, pos[:, :k], corners)

    @property
    def fps(self) -> float:
        return self.motion.fps

    @property
    def num_frames(self) -> int:
        return self.motion.num_frames

    def position(self, joint: str) -> np.ndarray:
        """(T, 3) [m] world position of the robot frame of SMPL joint ``joint``."""
        return self.frame_pos[:, self.names.index(joint)]

    @cached_property
    def sole_height(self) -> np.ndarray:
        """(T, 2) [m] height of the lowest corner of the left and right sole."""
        return self.corners[..., 2].min(axis=2)


__all__ = ["MotionSample"]
