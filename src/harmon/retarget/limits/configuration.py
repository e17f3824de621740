"""Joint position limits of the URDF, as bounds on one IK step (pink's ``ConfigurationLimit``).

For every joint with finite limits, ``q_min - q <= dq <= q_max - q`` in the tangent space
(``pinocchio.difference``, so no joint layout is assumed), of which one step may close ``gain``.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits.base import BoxLimit


class ConfigurationLimit(BoxLimit):
    """``q_min <= q <= q_max`` for the joints whose URDF limits are finite."""

    def __init__(self, model: pin.Model, gain: float = 0.5) -> None:
        indices: list[int] = []
        lower = model.lowerPositionLimit.copy()
        upper = model.upperPositionLimit.copy()
        self._free = np.ones(model.nq, dtype=bool)  # configuration coordinates without limits
        for joint in model.joints[1:]:
            span = slice(joint.idx_q, joint.idx_q + joint.nq)
            limited = (upper[span] < 1e20) & (lower[span] > -1e20) & (upper[span] > lower[span] + 1e-10)
            if joint.nq == joint.nv and limited.all():  # free flyers and unbounded joints are left out
                indices.extend(range(joint.idx_v, joint.idx_v + joint.nv))
                self._free[span] = False
        super().__init__(model.nv, np.array(indices, dtype=int))
        self.model = model
        self.gain = gain
        self._lower = lower
        self._upper = upper

    def distances(self, kinematics: FrameKinematics, start: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
        q = kinematics.q  # unlimited coordinates take the current value: their differences are zero
        lower = np.where(self._free, q, self._lower)
        upper = np.where(self._free, q, self._upper)
        to_lower = pin.difference(self.model, q, lower)[self.indices]
        to_upper = pin.difference(self.model, q, upper)[self.indices]
        return to_lower, to_upper


__all__ = ["ConfigurationLimit"]
