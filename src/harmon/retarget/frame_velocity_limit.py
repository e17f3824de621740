"""A velocity limit for a whole frame shared by several IK iterations.

pink's ``VelocityLimit`` bounds one step's displacement by ``dt * v_max``. When a frame takes several
iterations, this limit bounds their sum instead: each iteration may use what the earlier ones left
of the frame's budget ``dt * v_max`` around the previous frame's configuration.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from pink.limits import Limit

SPEED_MARGIN = 0.99  # share of the URDF velocity limit the IK may use


class FrameVelocityLimit(Limit):
    """Bounds the body joints' change since the frame's start to ``dt * v_max``."""

    def __init__(self, model: pin.Model, dt: float) -> None:
        self.nv = model.nv
        self.indices = np.arange(6, model.nv)  # tangent indices of the body joints (after the free flyer)
        self.projection = np.eye(model.nv)[self.indices]  # (nv - 6, nv)
        # (nv - 6,) [rad] per frame, a hair under the limit so the QP's tolerance never exceeds it
        self.budget = model.velocityLimit[self.indices] * dt * SPEED_MARGIN
        self.start = None  # (nq,) configuration at the frame's start

    def begin_frame(self, q: np.ndarray) -> None:
        self.start = np.array(q, dtype=float)

    def compute_qp_inequalities(self, configuration, dt: float):
        moved = configuration.q[7:] - self.start[7:]  # body joints: q index = tangent index + 1
        upper = np.maximum(self.budget - moved, 0.0)
        lower = np.maximum(self.budget + moved, 0.0)
        g = np.vstack([self.projection, -self.projection])
        h = np.concatenate([upper, lower])
        return g, h
