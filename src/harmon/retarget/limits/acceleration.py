"""A limit on how much a joint's speed may change from one frame to the next.

The position tasks barely see some joints: the shoulder yaw of a nearly straight arm turns the arm
about its own axis, so a small move of a wrist target can swing it from one side to the other in a
frame or two, a jolt no controller follows. This limit keeps the change of speed of every body
joint with a URDF velocity limit within ``share * v_max`` per frame:

    | (q - start) - v | <= share * dt * v_max

where ``start`` (nq,) is the configuration the frame started from and ``v`` (nv,) the step that
led to it from the frame before (``FrameContext.velocity``); ``q - start`` is the frame's step so far.
On a chain's first frame ``v`` is unknown and the limit is open. Unlike the other box limits its
bounds may exclude a step of zero (stopping a fast joint dead is a jolt too); where they conflict
with the limits before it, those win, and where the QP has no solution with it, the step is taken
without it (``yields``). Like the velocity limit it bounds
the whole frame, whatever the frame's iterations before used of it, and it is a speed limit: the
ideal chain tracks the human without it, and where the ideal moves a joint faster than it allows, the
solution catches up along the ideal's branch (``FrameSolver.frame``).
"""

from __future__ import annotations

from collections.abc import Collection

import numpy as np
import pinocchio as pin

from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits.velocity import FrameVelocityLimit


class FrameAccelerationLimit(FrameVelocityLimit):
    """``|(q - start) - v| <= share * dt * v_max`` for the joints with a URDF velocity limit."""

    name = "acceleration"
    speed_limit = True
    yields = True

    def __init__(self, model: pin.Model, share: float, joints: Collection[str] | None = None) -> None:
        """``joints``: the joints limited (every one with a URDF velocity limit by default)."""
        super().__init__(model, share, joints)  # ``speed``: (k,) [rad/s] the change of speed allowed per frame

    def distances(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
        if frame.velocity is None:
            open_ = np.full(len(self.indices), np.inf)
            return -open_, open_
        moved = kinematics.q[self.q_indices] - frame.start[self.q_indices]  # (k,) since the frame's start
        change = moved - frame.velocity[self.indices]  # (k,) [rad] change of the step so far
        budget = self.speed * frame.dt
        return -budget - change, budget - change

    def bounds(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
        """The bounds as they are: a step of zero (a joint stopped dead) may be what is out of reach.
        They always hold the previous frame's step, which the velocity limit allows too; where a
        joint limit leaves no room for them, the joint limit wins (``step.assemble``)."""
        return self.distances(kinematics, frame)


__all__ = ["FrameAccelerationLimit"]
