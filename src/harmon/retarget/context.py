"""What the tasks and limits of one frame see besides the robot's kinematics.

A motion's targets are stacked into arrays once per solve (``StackedTargets``); each QP step of
frame ``t`` hands its tasks and limits a ``FrameContext``: the frame's index, those arrays, the
configuration the frame started from and the time step. Tasks and limits keep no state of their own
between frames: everything that changes comes in here (``scratch``, one dict per solve, holds what a
limit may reuse within a frame).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class StackedTargets:
    """Every frame task's target and cost over a motion, and the soles' least heights, as arrays."""

    positions: np.ndarray  # (T, P, 3) [m] position targets
    rotations: np.ndarray  # (T, O, 3, 3) target frame rotations (neutral rotation included)
    orientation_cost: np.ndarray  # (T, O) [cost]/[rad], zero where a task is off
    clearance: np.ndarray  # (T, 2) [m] least height of the left and right sole's corners
    touching: dict[str, np.ndarray] = field(default_factory=dict)  # part pair -> (T,) bool: may touch

    @property
    def num_frames(self) -> int:
        return int(self.positions.shape[0])


@dataclass(frozen=True)
class FrameContext:
    """One frame of a motion as its QP steps see it."""

    t: int  # frame index
    targets: StackedTargets
    start: np.ndarray  # (nq,) the configuration the frame started from (the previous frame's solution)
    dt: float  # [s] time step of the motion
    # (nv,) [rad] the step from the frame before ``start`` to ``start``; None on a chain's first frame
    velocity: np.ndarray | None = None
    # what a limit computed at an earlier step of the same solve (one dict per solve): a limit may
    # keep its linearisation for the later steps of a frame instead of computing it again
    scratch: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)


__all__ = ["FrameContext", "StackedTargets"]
