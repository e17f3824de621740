"""A velocity limit for a whole frame, shared by the frame's IK iterations.

pink's ``VelocityLimit`` bounds one step's displacement by ``dt * v_max``. When a frame takes several
iterations, this limit bounds their sum instead: the body joints may move at most ``dt * v_max``
away from the frame's starting configuration ``start`` (the previous frame's solution), whatever
the iterations before used of it. The start comes in with every call: the limit keeps no state.
Only joints whose configuration and tangent spaces coincide (``nq == nv``) are limited, read through
the model's own configuration and tangent indices.
"""

from __future__ import annotations

from collections.abc import Collection

import numpy as np
import pinocchio as pin

from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits.base import BoxLimit


class FrameVelocityLimit(BoxLimit):
    """``|q - start| <= margin * dt * v_max`` for the joints with a URDF velocity limit."""

    name = "velocity"
    speed_limit = True

    def __init__(self, model: pin.Model, margin: float, joints: Collection[str] | None = None) -> None:
        """Every joint with a URDF velocity limit, or only those of them named in ``joints``."""
        indices: list[int] = []
        q_indices: list[int] = []
        for joint, name in zip(model.joints[1:], model.names[1:], strict=True):
            span = range(joint.idx_v, joint.idx_v + joint.nv)
            limit = model.velocityLimit[list(span)]
            limited = joint.nq == joint.nv and np.all((limit > 0) & (limit < 1e20))  # no free flyer, no zero limits
            if limited and (joints is None or name in joints):
                indices.extend(span)
                q_indices.extend(range(joint.idx_q, joint.idx_q + joint.nq))
        super().__init__(model.nv, np.array(indices, dtype=int))
        # (k,) configuration coordinates: for nq == nv joints the tangent difference is the plain one
        self.q_indices = np.array(q_indices, dtype=int)
        # (k,) [rad/s] a hair under the limit, so that the QP's tolerance never exceeds it
        self.speed = model.velocityLimit[self.indices] * margin

    def distances(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
        moved = kinematics.q[self.q_indices] - frame.start[self.q_indices]  # (k,) since the frame's start
        budget = self.speed * frame.dt
        return -budget - moved, budget - moved


__all__ = ["FrameVelocityLimit"]
