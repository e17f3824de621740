"""A damping task: every tangent coordinate's step kept small (pink's ``DampingTask``).

Its error is the step itself, measured from the current configuration: zero before the step, with
the identity as Jacobian, so it adds ``diag(c^2)`` to the Hessian and nothing to the linear term.
It keeps still the joints that the frame tasks barely see, and its tiny share on every coordinate
(the Tikhonov damping) keeps the Hessian positive definite.
"""

from __future__ import annotations

import numpy as np

from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.tasks.base import Task


class DampingTask(Task):
    """``cost`` (nv,) [cost]/[rad] on each tangent coordinate's step."""

    def __init__(self, cost: np.ndarray) -> None:
        self.cost = np.asarray(cost, dtype=float).copy()  # (nv,)
        self.weight = self.cost**2  # (nv,)

    def compute_error(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        return np.zeros(len(self.cost))

    def compute_jacobian(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        return np.eye(len(self.cost))

    def compute_cost(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        return self.cost

    def add_objective(
        self, hessian: np.ndarray, linear: np.ndarray, kinematics: FrameKinematics, frame: FrameContext
    ) -> None:
        hessian.flat[:: hessian.shape[0] + 1] += self.weight


__all__ = ["DampingTask"]
