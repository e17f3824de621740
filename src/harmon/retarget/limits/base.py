"""What every IK limit provides: the constrained values and their linearisation.

A limit keeps ``g(q) <= 0`` for some values ``g`` (m,). One IK step ``dq`` may close a share
``gain`` of the remaining distance: ``g(q) + G dq <= (1 - gain) g(q)`` with ``G = dg / d(dq)``
(m, nv), that is ``G dq <= h = -gain g(q)``. ``values`` returns ``g`` so that tests can check ``G``
against finite differences. Limits hold only constants; everything that changes from frame to
frame (the frame's start configuration, its time step, its targets) comes in as the
``FrameContext``.

The solver (``retarget.step``) iterates a list of limits: a ``BoxLimit`` gives its bounds on some
tangent coordinates (handed to the QP as simple bounds, the fast path), any other limit gives rows.
A limit on speed (``speed_limit``) is left out of the ideal chain, which tracks the human as if the
robot were fast enough (``Retargeter``).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np

from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics


class Limit(ABC):
    """Linear inequalities on the tangent displacement of one IK step."""

    name: ClassVar[str] = "limit"  # how a failure names it
    speed_limit: ClassVar[bool] = False  # a budget on how fast the robot moves (left out of the ideal chain)
    yields: ClassVar[bool] = False  # left out of a step whose QP has no solution with it

    @abstractmethod
    def values(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(m,) the constrained values ``g`` at the current configuration (feasible where ``<= 0``)."""

    @abstractmethod
    def compute_qp_inequalities(
        self, kinematics: FrameKinematics, frame: FrameContext
    ) -> tuple[np.ndarray, np.ndarray]:
        """``G`` (m, nv) and ``h`` (m,) such that the step must satisfy ``G dq <= h``."""

    def moved_by(self, kinematics: FrameKinematics) -> np.ndarray:
        """(nv,) bool: the tangent coordinates that can move the values (all, unless a limit knows
        better): a step that moves none of them leaves the limit out (``FrameSolver``)."""
        return np.ones(kinematics.model.nv, dtype=bool)


class BoxLimit(Limit):
    """A limit on some tangent coordinates only: ``lower <= dq[indices] <= upper``.

    Subclasses give the signed distances (k,) from the current configuration to the lower edge
    (``<= 0`` when feasible) and to the upper edge (``>= 0``); the values are ``[-upper ; lower]``,
    so ``G`` is the constant selection ``[P ; -P]`` (2k, nv), built once.
    """

    gain: float = 1.0

    def __init__(self, nv: int, indices: np.ndarray) -> None:
        self.indices = np.asarray(indices, dtype=int)  # (k,) tangent coordinates bounded
        projection = np.eye(nv)[self.indices]
        self.selection = np.vstack([projection, -projection])  # (2k, nv)
        self.selection.setflags(write=False)

    @abstractmethod
    def distances(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
        """Tangent distances (k,) to the lower and the upper edge."""

    def bounds(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper bounds (k,) on ``dq[indices]`` for one step (never excluding ``dq = 0``)."""
        lower, upper = self.distances(kinematics, frame)
        return self.gain * np.minimum(lower, 0.0), self.gain * np.maximum(upper, 0.0)

    def values(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        lower, upper = self.distances(kinematics, frame)
        return np.concatenate([-upper, lower])

    def compute_qp_inequalities(
        self, kinematics: FrameKinematics, frame: FrameContext
    ) -> tuple[np.ndarray, np.ndarray]:
        lower, upper = self.bounds(kinematics, frame)
        return self.selection, np.concatenate([upper, -lower])


__all__ = ["BoxLimit", "Limit"]
