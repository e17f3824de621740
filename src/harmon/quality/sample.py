"""A robot motion with its one forward-kinematics pass (``harmon.kinematics``) and, when known, the
human it came from: what every quality metric reads."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.kinematics import MotionKinematics
from harmon.robots.model import RobotModel
from harmon.types import HumanMotion, RobotMotion


@dataclass(frozen=True)
class MotionSample:
    """A robot motion's kinematics, and the human it came from when known."""

    kinematics: MotionKinematics
    human: HumanMotion | None

    @classmethod
    def of(
        cls,
        motion: RobotMotion,
        robot: RobotModel,
        human: HumanMotion | None = None,
        kinematics: MotionKinematics | None = None,
    ) -> MotionSample:
        return cls(kinematics or MotionKinematics.of(motion, robot), human)

    @property
    def motion(self) -> RobotMotion:
        return self.kinematics.motion

    @property
    def robot(self) -> RobotModel:
        return self.kinematics.robot

    @property
    def q(self) -> np.ndarray:
        """(T, nq) Pinocchio configurations of the full model."""
        return self.kinematics.q

    @property
    def names(self) -> tuple[str, ...]:
        """SMPL joints with a robot frame (the spec's retargeting frames)."""
        return tuple(self.robot.spec.retarget_frames)

    @property
    def corners(self) -> np.ndarray:
        """(T, 2, 4, 3) [m] world corners of the left and right soles."""
        return self.kinematics.sole_corners

    @property
    def sole_height(self) -> np.ndarray:
        """(T, 2) [m] height of the lowest point of the left and right foot."""
        return self.kinematics.sole_height

    @property
    def fps(self) -> float:
        return self.motion.fps

    @property
    def num_frames(self) -> int:
        return self.motion.num_frames

    def position(self, joint: str) -> np.ndarray:
        """(T, 3) [m] world position of the robot frame of SMPL joint ``joint``."""
        return self.kinematics.retarget_position(joint)


__all__ = ["MotionSample"]
