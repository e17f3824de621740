"""Joint position limits of the URDF, as bounds on one IK step (pink's ``ConfigurationLimit``).

For every joint with finite limits, ``q_min - q <= dq <= q_max - q`` in the tangent space, of which
one step may close ``gain``. Only joints whose configuration and tangent spaces coincide (``nq ==
nv``: revolute, prismatic) are bounded, so the tangent difference of one of their coordinates is
the plain difference, read through the model's own configuration and tangent indices.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits.base import BoxLimit


class ConfigurationLimit(BoxLimit):
    """``q_min <= q <= q_max`` for the joints whose URDF limits are finite."""

    name = "configuration"

    def __init__(self, model: pin.Model, gain: float) -> None:
        indices: list[int] = []
        q_indices: list[int] = []
        lower = model.lowerPositionLimit
        upper = model.upperPositionLimit
        for joint in model.joints[1:]:
            span = slice(joint.idx_q, joint.idx_q + joint.nq)
            limited = (upper[span] < 1e20) & (lower[span] > -1e20) & (upper[span] > lower[span] + 1e-10)
            if joint.nq == joint.nv and limited.all():  # free flyers and unbounded joints are left out
                indices.extend(range(joint.idx_v, joint.idx_v + joint.nv))
                q_indices.extend(range(joint.idx_q, joint.idx_q + joint.nq))
        super().__init__(model.nv, np.array(indices, dtype=int))
        self.q_indices = np.array(q_indices, dtype=int)  # (k,) their configuration coordinates
        self.gain = gain
        self.lower = lower[self.q_indices].copy()  # (k,) [rad] or [m]
        self.upper = upper[self.q_indices].copy()

    def distances(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
        q = kinematics.q[self.q_indices]
        return self.lower - q, self.upper - q


__all__ = ["ConfigurationLimit"]
