"""The upper body solved again on the filtered pelvis and legs, so that the gesture keeps its meaning.

The filter moves and tilts the pelvis and solves the legs again; the waist, arms and head keep their
joint angles and ride on the pelvis. A hand that hung beside the thigh can then end up inside it (the
pelvis tilted towards that side, the stance leg turned under it). Here the retargeter's IK solves the
waist, head and arms again with its every limit (the self-collision limit among them), the floating
base and the legs held exactly as the filter planned them, for the IK targets moved with the pelvis
(``harmon.dynamics.filter_result``). Frames whose base and legs the filter left as they were keep
their upper body; each run of moved frames continues until the solution rejoins the motion.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.retarget import RetargetResult
from harmon.retarget.editing import UpperBodySolve, reduced_q, resolve_upper_body
from harmon.retarget.retarget import get_retargeter
from harmon.retarget.targets import IkTargets
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

MOVED = 1e-6  # [m] or [rad]: a frame whose base and legs moved less than this keeps its upper body


@dataclass(frozen=True)
class UpperBody:
    """The filtered motion with its upper body solved again, and what the IK reports of it."""

    solved: UpperBodySolve
    frames: int  # frames whose base or legs the filter moved (solved again)
    keypoint_error: dict  # ``keypoint_errors`` of the re-solved motion against the moved targets

    @property
    def motion(self) -> RobotMotion:
        return self.solved.motion


def moved_frames(before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """(T,) bool: frames whose reduced configurations (T, nq) differ by more than ``MOVED``."""
    return np.asarray(np.abs(after - before).max(axis=1) > MOVED)


def solve_upper_body_on(
    result: RetargetResult, robot: RobotModel, motion: RobotMotion, targets: IkTargets, stay: float
) -> UpperBody:
    """The waist, head and arms of ``motion`` (the filtered ``result.motion``) solved again for
    ``targets`` with the IK config ``result`` was retargeted with, its base and legs held, pulled
    towards their own joints with ``stay`` [cost]/[rad]."""
    retargeter = get_retargeter(robot, result.config)
    changed = moved_frames(reduced_q(robot, retargeter, result.motion), reduced_q(robot, retargeter, motion))
    solved = resolve_upper_body(robot, retargeter, motion, targets, changed, separate=True, stay=stay)
    return UpperBody(solved, int(changed.sum()), solved.keypoint_error(retargeter, targets))


__all__ = ["MOVED", "UpperBody", "moved_frames", "solve_upper_body_on"]
