"""Physical quality of a robot motion: one module per metric family, one entry point.

``assess`` sweeps the motion's kinematics once (``MotionSample``) and measures foot contact
(``feet``), self-collision (``collision``), joint limits and accelerations (``joints``), tracking
of the human (``tracking``, when the human is known), standing balance (``balance``) and dynamic
consistency (``dynamics``: the push from outside the motion needs, its ZMP, its flights);
``checks`` holds the documented pass/fail thresholds. The families can be used alone by other tools.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from harmon.quality.balance import balance_quality
from harmon.quality.checks import THRESHOLDS, Check, run_checks
from harmon.quality.collision import collision_quality
from harmon.quality.dynamics import dynamics_quality
from harmon.quality.feet import foot_quality
from harmon.quality.joints import joint_quality
from harmon.quality.sample import MotionSample
from harmon.quality.tracking import tracking_quality
from harmon.retarget.targets import IkTargets
from harmon.robots.model import RobotModel, load_robot
from harmon.types import HumanMotion, RobotMotion


@dataclass(frozen=True)
class Quality:
    metrics: dict[str, dict[str, Any] | None]  # family -> field -> value (None: not measurable)
    checks: tuple[Check, ...]

    @property
    def passed(self) -> bool:
        return all(c.passed is not False for c in self.checks)

    @property
    def failed(self) -> tuple[Check, ...]:
        return tuple(c for c in self.checks if c.passed is False)

    def as_dict(self) -> dict[str, Any]:
        return {**self.metrics, "checks": [c.as_dict() for c in self.checks], "passed": self.passed}


def assess(
    motion: RobotMotion,
    human: HumanMotion | None = None,
    *,
    targets: IkTargets | None = None,
    robot: RobotModel | None = None,
    collisions: bool = True,
) -> Quality:
    """Every metric of ``motion``; ``human`` (same frames) enables tracking, ``targets`` (the IK's own,
    in the motion's frame) makes its keypoint errors exact."""
    robot = robot or load_robot(motion.robot)
    sample = MotionSample.of(motion, robot, human)
    tracking = tracking_quality(sample, targets)
    metrics: dict[str, dict[str, Any] | None] = {
        "feet": foot_quality(sample).as_dict(),
        "collision": collision_quality(sample).as_dict() if collisions else None,
        "joints": joint_quality(sample).as_dict(),
        "tracking": tracking.as_dict() if tracking is not None else None,
        "balance": balance_quality(sample).as_dict(),
        "dynamics": dynamics_quality(sample).as_dict(),
    }
    return Quality(metrics, tuple(run_checks(metrics)))


HUMAN_FILE = "human_motion.npy"


def assess_file(path: Path | str, *, collisions: bool = True) -> tuple[Quality, RobotMotion, HumanMotion | None]:
    """``assess`` of a ``motion.npz`` (or a folder holding one); the ``human_motion.npy`` beside it, when
    there is one with as many frames, enables the tracking metrics."""
    from harmon.errors import InputError
    from harmon.io.motion_file import load_robot_motion, resolve_motion_path

    motion_path = resolve_motion_path(path)
    motion = load_robot_motion(motion_path)
    human = None
    human_path = motion_path.parent / HUMAN_FILE
    if human_path.is_file():
        try:
            joints = np.load(human_path, allow_pickle=False)
        except (ValueError, OSError, EOFError) as exc:
            raise InputError(str(human_path), f"cannot read human motion ({exc})") from None
        if joints.ndim == 3 and len(joints) == motion.num_frames:
            human = HumanMotion(joints, fps=motion.fps, source=str(human_path))
    return assess(motion, human, collisions=collisions), motion, human


__all__ = ["HUMAN_FILE", "THRESHOLDS", "Check", "MotionSample", "Quality", "assess", "assess_file"]
