"""A posture task: every body joint pulled towards a reference configuration, each with its own cost.

The error is ``e = q ⊖ q_ref`` on the tangent space (``pinocchio.difference``, so joints with other
configuration spaces are handled) and its Jacobian the identity: the task adds ``diag(c^2)`` to the
QP Hessian and ``c^2 e`` to its linear term. With ``reference`` None the reference is the model's
neutral configuration; the catch-up of a robot too slow for the human is a posture task towards the
ideal configuration of its frame.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.tasks.base import Task


class PostureTask(Task):
    """Body joints towards ``reference`` (nq,) with ``cost`` (nv,) [cost]/[rad] (zero on the free flyer)."""

    def __init__(self, model: pin.Model, cost: np.ndarray, reference: np.ndarray | None = None) -> None:
        self.model = model
        self.cost = np.asarray(cost, dtype=float).copy()  # (nv,)
        self.weight = self.cost**2  # (nv,)
        self.reference = pin.neutral(model) if reference is None else np.array(reference, dtype=float)

    def target(self, frame: FrameContext) -> np.ndarray:
        """(nq,) the configuration the joints are pulled towards at ``frame``."""
        return self.reference

    def compute_error(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(nv,) tangent displacement from the target to the current configuration."""
        return pin.difference(self.model, self.target(frame), kinematics.q)

    def compute_jacobian(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(nv, nv) the identity, exact on the body joints (the free flyer's cost is zero)."""
        return np.eye(self.model.nv)

    def compute_cost(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        return self.cost

    def add_objective(
        self, hessian: np.ndarray, linear: np.ndarray, kinematics: FrameKinematics, frame: FrameContext
    ) -> None:
        hessian.flat[:: hessian.shape[0] + 1] += self.weight
        linear += self.weight * self.compute_error(kinematics, frame)


class TrajectoryPostureTask(PostureTask):
    """Body joints towards the configuration of a trajectory (T, nq) at each frame, with ``cost`` (nv,)
    [cost]/[rad]: a motion solved again stays near the motion it came from where nothing else moves it."""

    def __init__(self, model: pin.Model, cost: np.ndarray, trajectory: np.ndarray) -> None:
        self.trajectory = np.asarray(trajectory, dtype=float)  # (T, nq)
        super().__init__(model, cost, self.trajectory[0])

    def target(self, frame: FrameContext) -> np.ndarray:
        return self.trajectory[frame.t]


__all__ = ["PostureTask", "TrajectoryPostureTask"]
