"""A separation task: pairs of links closer than a distance pulled back out to it.

The self-collision limit is a velocity damper: a pair inside its safety distance may not come
closer, so a step that stands still stays feasible, but nothing pushes it out. That is enough while
the QP moves both links; when the solve holds one of them on a given trajectory (the upper body
solved again on legs the dynamics filter re-planned, ``Retargeter.solve_upper_body``), the held link
can move into the other between two frames and the pair stays inside. This task wants, for each
pair closer than ``distance`` (``SelfCollisionLimit.within``: coal's distance ``d`` and the limit's
row ``G = -dd/d(dq)``), the error ``e = distance - d`` [m] to vanish; along a step ``e + G dq``, so
its Jacobian is ``G``. A distance a little above the safety distance and a cost near the frame
tasks' make a soft cushion: a hand starts to give way as a thigh comes near, over several frames,
instead of jumping out of it once inside (a jolt of the shoulder).
"""

from __future__ import annotations

import numpy as np

from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits.self_collision import SelfCollisionLimit
from harmon.retarget.tasks.base import Task


class SeparationTask(Task):
    """Pairs of ``limit`` closer than ``distance`` [m] pulled out to it with ``cost`` [cost]/[m]."""

    def __init__(self, limit: SelfCollisionLimit, distance: float, cost: float) -> None:
        self.limit = limit
        self.distance = float(distance)
        self.cost = float(cost)

    def compute_error(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(k,) [m] how far each pair closer than ``distance`` is inside it."""
        return self.distance - self.limit.within(kinematics, frame, self.distance)[1]

    def compute_jacobian(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(k, nv) the limit's rows ``G`` of those pairs: ``de = -dd = G dq``."""
        return self.limit.within(kinematics, frame, self.distance)[0]

    def compute_cost(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        return np.full(len(self.limit.within(kinematics, frame, self.distance)[1]), self.cost)

    def add_objective(
        self, hessian: np.ndarray, linear: np.ndarray, kinematics: FrameKinematics, frame: FrameContext
    ) -> None:
        rows, d = self.limit.within(kinematics, frame, self.distance)  # one distance query for the three terms
        if len(d) == 0:
            return
        jac = self.cost * rows
        hessian += jac.T @ jac
        linear += jac.T @ (self.cost * (self.distance - d))


__all__ = ["SeparationTask"]
