"""One IK step: the objective of a list of tasks and the constraints of a list of limits, as one QP.

Every task adds its terms to the Hessian and linear term (``Task.add_objective``). Every limit is
asked for its inequalities at the current configuration: a ``BoxLimit`` for its bounds on its
tangent coordinates (intersected into the QP's simple bounds, in order: where a later box would
leave no room, the earlier ones win), any other for rows ``G dq <= h``
(stacked, each block recorded with its limit's name so that a failure can say which one).

A step may move only some coordinates (``Body``): with the floating base and the legs held, the QP
has the upper body's tangent coordinates only, and a limit's rows that none of them moves are left
out (they constrain nothing the step can change: the floor, for a held pair of legs).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits import BoxLimit, Limit
from harmon.retarget.qp import QpProblem
from harmon.retarget.tasks import Task


class Body:
    """Which coordinates a step moves: all of them (this class), or a ``HeldBody``'s."""

    free: np.ndarray | None = None  # (k,) tangent coordinates the QP solves; None: every one
    free_block: tuple[np.ndarray, ...] | None = None  # ``np.ix_(free, free)``: the QP's block of the Hessian
    name = "whole body"

    def held(self, q: np.ndarray, t: int) -> np.ndarray:
        """(nq,) ``q`` with the held coordinates where frame ``t`` holds them (``q`` itself: none)."""
        return q

    def keep(self, q: np.ndarray, before: np.ndarray) -> np.ndarray:
        """After a step from ``before`` to ``q`` (nq,): the held coordinates exactly as they were."""
        return q


class HeldBody(Body):
    """The configuration coordinates ``held_q`` follow ``trajectory`` (T, nq); the QP solves ``free``."""

    name = "upper body"

    def __init__(self, trajectory: np.ndarray, held_q: np.ndarray, free: np.ndarray) -> None:
        self.trajectory = trajectory
        self.held_q = held_q  # (h,) configuration coordinates of the held joints
        self.free = free  # (k,) tangent coordinates of the others
        self.free_block = np.ix_(free, free)

    def held(self, q: np.ndarray, t: int) -> np.ndarray:
        q = q.copy()
        q[self.held_q] = self.trajectory[t, self.held_q]
        return q

    def keep(self, q: np.ndarray, before: np.ndarray) -> np.ndarray:
        q[self.held_q] = before[self.held_q]  # exactly, not renormalised by the integration
        return q


def objective(tasks: Sequence[Task], kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
    """The Hessian (nv, nv) and linear term (nv,) of ``tasks`` at the current configuration."""
    nv = kinematics.model.nv
    hessian = np.zeros((nv, nv))
    linear = np.zeros(nv)
    for task in tasks:
        task.add_objective(hessian, linear, kinematics, frame)
    return hessian, linear


def assemble(
    hessian: np.ndarray,
    linear: np.ndarray,
    limits: Sequence[Limit],
    kinematics: FrameKinematics,
    frame: FrameContext,
    body: Body,
) -> QpProblem:
    """The step's QP over ``body``'s free coordinates, with the constraints of ``limits``."""
    nv = kinematics.model.nv
    lower = np.full(nv, -np.inf)
    upper = np.full(nv, np.inf)
    blocks: list[tuple[str, np.ndarray, np.ndarray]] = []
    for limit in limits:
        if isinstance(limit, BoxLimit):
            lo, hi = limit.bounds(kinematics, frame)
            idx = limit.indices
            # the limits before it win: a bound that would empty the interval stops at its edge
            # (``np.clip``, written as its two ufuncs)
            was_lower, was_upper = lower[idx], upper[idx]
            lower[idx] = np.minimum(np.maximum(lo, was_lower), was_upper)
            upper[idx] = np.minimum(np.maximum(hi, lower[idx]), was_upper)
        else:
            rows, bound = limit.compute_qp_inequalities(kinematics, frame)
            blocks.append((limit.name, rows, bound))
    free = body.free
    if free is not None:
        block = body.free_block if body.free_block is not None else np.ix_(free, free)
        hessian, linear, lower, upper = hessian[block], linear[free], lower[free], upper[free]
        blocks = [(name, rows[:, free], bound) for name, rows, bound in blocks]
        blocks = [
            (name, rows[moved], bound[moved]) for name, rows, bound in blocks if (moved := rows.any(axis=1)).any()
        ]
    return _problem(hessian, linear, lower, upper, blocks)


def _problem(
    hessian: np.ndarray,
    linear: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    blocks: list[tuple[str, np.ndarray, np.ndarray]],
) -> QpProblem:
    n = len(linear)
    if not blocks:
        rows, bound = np.zeros((0, n)), np.zeros(0)
    elif len(blocks) == 1:
        rows, bound = blocks[0][1], blocks[0][2]
    else:
        rows, bound = np.concatenate([b[1] for b in blocks]), np.concatenate([b[2] for b in blocks])
    owners = tuple((name, len(bound)) for name, _, bound in blocks)
    return QpProblem(hessian, linear, lower, upper, rows, bound, owners)


def scatter(dq: np.ndarray, body: Body, nv: int) -> np.ndarray:
    """(nv,) the step of the free coordinates ``dq``, zero on the held ones."""
    if body.free is None:
        return dq
    out = np.zeros(nv)
    out[body.free] = dq
    return out


__all__ = ["Body", "HeldBody", "assemble", "objective", "scatter"]
