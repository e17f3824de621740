"""A posture task: every body joint pulled towards a reference configuration, each with its own cost.

The error is ``e = q_ref - q`` on the body joints (``pinocchio.difference``, so joints with other
configuration spaces are handled) and the Jacobian is the identity on their tangent coordinates:
the task adds ``diag(c^2)`` to the QP Hessian and ``-c^2 e`` to its linear term.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin


class PostureTask:
    """Body joints towards ``reference`` (nq,) with ``cost`` (nv,) [cost]/[rad] (zero on the free flyer)."""

    def __init__(self, model: pin.Model, cost: np.ndarray, reference: np.ndarray | None = None) -> None:
        self.model = model
        self.weight = np.asarray(cost, dtype=float) ** 2  # (nv,)
        self.reference = pin.neutral(model) if reference is None else np.asarray(reference, dtype=float)

    def compute_error(self, q: np.ndarray) -> np.ndarray:
        """(nv,) tangent displacement from ``q`` to the reference."""
        return pin.difference(self.model, q, self.reference)

    def add_to(self, hessian: np.ndarray, linear: np.ndarray, q: np.ndarray) -> None:
        """In place: the task's terms added to a QP objective at ``q``."""
        hessian.flat[:: hessian.shape[0] + 1] += self.weight
        linear -= self.weight * self.compute_error(q)


__all__ = ["PostureTask"]
