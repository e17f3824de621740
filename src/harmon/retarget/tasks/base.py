"""What every IK task provides: an error, its Jacobian, a cost, and the QP objective they make.

A task wants its error ``e(q)`` (k,) to vanish. Over one step ``dq`` in the tangent space it is
linearised as ``e(q ⊕ dq) ~ e(q) + J dq`` with ``J = de / d(dq)`` (k, nv), pink's convention, and
weighted by its cost ``w`` (k,): the task adds ``1/2 |diag(w) (J dq + e)|^2`` to the step's
objective, that is ``J^T W^2 J`` to the Hessian and ``J^T W^2 e`` to the linear term. Subclasses
may add the same terms faster than through ``compute_jacobian`` (a diagonal Jacobian, a stacked
one), which ``add_objective`` is for; tests check ``compute_jacobian`` against finite differences.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics


class Task(ABC):
    """One term of the objective of an IK step at a frame."""

    @abstractmethod
    def compute_error(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(k,) the task's error at the current configuration."""

    @abstractmethod
    def compute_jacobian(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(k, nv) the error's derivative along a tangent step."""

    @abstractmethod
    def compute_cost(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(k,) weight of each error coordinate at this frame."""

    def add_objective(
        self, hessian: np.ndarray, linear: np.ndarray, kinematics: FrameKinematics, frame: FrameContext
    ) -> None:
        """In place: the task's terms added to a step's Hessian (nv, nv) and linear term (nv,)."""
        cost = self.compute_cost(kinematics, frame)
        jac = cost[:, None] * self.compute_jacobian(kinematics, frame)
        hessian += jac.T @ jac
        linear += jac.T @ (cost * self.compute_error(kinematics, frame))


__all__ = ["Task"]
