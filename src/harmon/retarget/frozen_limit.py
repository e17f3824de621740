"""An IK constraint that holds some degrees of freedom still (zero displacement)."""

from __future__ import annotations

import numpy as np
from pink.limits import Limit


class FrozenLimit(Limit):
    """``dq[i] = 0`` for every tangent index ``i`` given (written as two inequalities)."""

    def __init__(self, nv: int, indices: np.ndarray) -> None:
        projection = np.eye(nv)[np.asarray(indices, dtype=int)]  # (k, nv)
        self.g = np.vstack([projection, -projection])
        self.h = np.zeros(2 * len(indices))

    def compute_qp_inequalities(self, configuration, dt: float):
        return self.g, self.h
