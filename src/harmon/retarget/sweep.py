"""Frames of one motion solved one at a time: the QP steps of a frame, and the two chains.

A ``FrameSolver`` holds what stays the same over one solve (the stacked targets, the time step,
the tasks and limits, which coordinates move) and works in place on the retargeter's kinematics,
which hold the previous frame's solution when a frame begins. ``Retargeter`` decides which frames
to solve (every one, or runs of changed frames until they rejoin an earlier solution).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from harmon.retarget.context import FrameContext, StackedTargets
from harmon.retarget.limits import BoxLimit, Limit
from harmon.retarget.qp import QpError, infeasible_limits, solve_qp
from harmon.retarget.solution import IkFailure
from harmon.retarget.step import Body, assemble, objective, scatter
from harmon.retarget.tasks import PostureTask, Task

BASE = 6  # tangent coordinates of the floating base

if TYPE_CHECKING:
    from harmon.retarget.ik import Retargeter


class FrameSolver:
    """One motion's frames on ``retargeter.kinematics``, under ``mode`` (named in failures)."""

    def __init__(
        self,
        retargeter: Retargeter,
        targets: StackedTargets,
        dt: float,
        mode: str,
        body: Body,
        tasks: tuple[Task, ...] = (),
    ) -> None:
        self.ik = retargeter
        self.kinematics = retargeter.kinematics
        self.targets = targets
        self.dt = dt  # [s]
        self.mode = mode
        self.body = body
        self.config = retargeter.config
        self.tasks: tuple[Task, ...] = (*retargeter.tasks, *tasks)  # the retargeter's, and ``tasks`` besides
        free = body.free
        # a limit whose values none of the free coordinates moves constrains nothing the steps change
        self.limits: tuple[Limit, ...] = tuple(
            limit for limit in retargeter.limits if free is None or limit.moved_by(self.kinematics)[free].any()
        )
        self.ideal_limits = tuple(limit for limit in self.limits if not limit.speed_limit)
        self.speed_limits = tuple(limit for limit in self.limits if limit.speed_limit)
        # (m,) bool per speed limit: its values on coordinates the steps move (a held joint is not theirs)
        self.budget_rows = tuple(self._rows_moved(limit) for limit in self.speed_limits)
        self.steps = 0
        self.predicted = np.zeros((0, 3))  # (K, 3) [m] the last step's predicted convergence errors
        self.scratch: dict[str, object] = {}  # the limits' per-solve reuse (``FrameContext.scratch``)
        # the last frame solved (t, its solution (nq,)) and the step (nv,) into it from the frame before
        self.last: tuple[int, np.ndarray] | None = None
        self.step_into: np.ndarray | None = None

    def _rows_moved(self, limit: Limit) -> np.ndarray | slice:
        free = self.body.free
        if free is None or not isinstance(limit, BoxLimit):
            return slice(None)
        moved = np.isin(limit.indices, free)
        return np.concatenate([moved, moved])

    def context(self, t: int, start: np.ndarray, velocity: np.ndarray | None = None) -> FrameContext:
        return FrameContext(t=t, targets=self.targets, start=start, dt=self.dt, scratch=self.scratch, velocity=velocity)

    def remember(self, t: int, solution: np.ndarray) -> None:
        """Frame ``t`` is solved: its solution (nq,) gives the next frame's speed."""
        last = self.last
        self.step_into = pin.difference(self.ik.model, last[1], solution) if last and last[0] == t - 1 else None
        self.last = (t, solution.copy())

    def velocity(self, t: int) -> np.ndarray | None:
        """(nv,) the solution's step into frame ``t - 1``, when known (the acceleration limit's speed)."""
        return self.step_into if self.last is not None and self.last[0] == t - 1 else None

    # ---- one step ----------------------------------------------------------------------------
    def step(
        self,
        frame: FrameContext,
        tasks: Sequence[Task],
        limits: Sequence[Limit],
        phase: str,
        max_turn: float | None = None,
    ) -> None:
        """One QP step of frame ``frame.t`` in place; ``phase`` names the chain in a failure. A step
        turning a body joint more than ``max_turn`` [rad] is shortened to that (every limit allows
        standing still, so a shorter step along the same direction stays feasible)."""
        kin = self.kinematics
        hessian, linear = objective(tasks, kin, frame)
        problem = assemble(hessian, linear, limits, kin, frame, self.body)
        solver = self.config.solver
        try:
            dq = solve_qp(problem, solver)
        except QpError as exc:
            firm = [limit for limit in limits if not limit.yields]
            if len(firm) < len(limits):  # without the limits that yield to the others
                problem = assemble(hessian, linear, firm, kin, frame, self.body)
                try:
                    dq = solve_qp(problem, solver)
                except QpError:
                    pass
                else:
                    self._take(frame, dq, max_turn)
                    return
            culprits = infeasible_limits(problem, solver)
            raise IkFailure(frame.t, f"{self.mode}, {phase}", exc, problem, culprits) from exc
        self._take(frame, dq, max_turn)

    def _take(self, frame: FrameContext, dq: np.ndarray, max_turn: float | None) -> None:
        """The step's solution ``dq`` (free coordinates) applied in place, shortened to ``max_turn``."""
        kin = self.kinematics
        before = kin.q
        step = scatter(dq, self.body, self.ik.model.nv)
        if max_turn is not None and (turn := float(np.max(np.abs(step[BASE:]), initial=0.0))) > max_turn:
            step = step * (max_turn / turn)
        self.predicted = self.ik.frame_tasks.predicted_errors(kin, self.targets, frame.t, step)
        kin.update(self.body.keep(kin.integrate(step), before))
        self.steps += 1

    def iterate(
        self,
        t: int,
        start: np.ndarray,
        tasks: Sequence[Task],
        limits: Sequence[Limit],
        phase: str,
        velocity: np.ndarray | None = None,
    ) -> None:
        """Frame ``t`` solved in place from the configuration held, the frame having begun at ``start``
        (nq,), reached by the step ``velocity`` (nv,) when known."""
        cfg = self.config
        frame = self.context(t, start, velocity)
        error = np.inf
        for _ in range(cfg.max_iterations):
            self.step(frame, tasks, limits, phase)
            errors = self.ik.frame_tasks.convergence_errors(self.kinematics, self.targets, t)  # (K, 3) [m]
            previous, error = error, float(np.sqrt(np.einsum("ki,ki->k", errors, errors).max()))
            missed = errors - self.predicted  # what the step's linear model got wrong
            unforeseen = float(np.sqrt(np.einsum("ki,ki->k", missed, missed).max()))
            if error < cfg.tolerance or error > cfg.progress * previous or unforeseen < (1.0 - cfg.progress) * error:
                break  # close enough, or another iteration would not help much

    def warm_up(self) -> np.ndarray:
        """Frame 0 converged from the configuration held (no previous frame, no speed limit);
        returns its ideal, the solution itself."""
        kin = self.kinematics
        start = kin.q
        for _ in range(self.config.warmup_iterations):
            before = kin.q
            # a fresh context per step: what the limits carry between steps (the self-collision
            # limit's distances, first order along their rows) would drift over the warm-up's long
            # way and let a forearm into a hip unseen (Qinglong, from its standing pose)
            frame = FrameContext(t=0, targets=self.targets, start=start, dt=self.dt, scratch={})
            self.step(frame, self.tasks, self.ideal_limits, "warm-up", self.config.warmup_max_turn)
            if np.max(np.abs(pin.difference(self.ik.model, before, kin.q))) < self.config.warmup_step:
                break
        return kin.q

    # ---- one frame ---------------------------------------------------------------------------
    def within_budget(self, t: int, previous: np.ndarray, velocity: np.ndarray | None) -> bool:
        """Whether the configuration held is within every speed limit of the frame begun at ``previous``
        (nq,), reached by the step ``velocity`` (nv,)."""
        frame = self.context(t, previous, velocity)
        return all(
            bool(np.all(limit.values(self.kinematics, frame)[rows] <= 0.0))
            for limit, rows in zip(self.speed_limits, self.budget_rows, strict=True)
        )

    def frame(self, t: int, ideal: np.ndarray) -> np.ndarray:
        """Frame ``t`` from the previous solution held in the kinematics; returns the new ideal.

        Two chains run side by side. The ideal one tracks the targets without the speed limits,
        warm-started from its own previous frame ``ideal`` (nq,); where it stays within the velocity
        budget of the previous solution, it is the solution. Where it would move faster, the
        solution moves within the budget and is pulled towards the ideal configuration in joint
        space, so that a robot too slow for the human keeps to the same arm and leg branches and
        catches up along them, instead of finding another way to its targets that it then cannot
        leave (an arm swung over the shoulder's limit).
        """
        kin = self.kinematics
        previous = self.body.held(kin.q, t)  # the previous solution with frame t's held coordinates
        ideal = self.body.held(ideal, t)
        speed = self.velocity(t)
        if not np.array_equal(ideal, kin.q):
            kin.update(ideal)
        self.iterate(t, kin.q, self.tasks, self.ideal_limits, "ideal chain")
        ideal = kin.q
        if not self.within_budget(t, previous, speed):
            kin.update(previous)
            toward = PostureTask(self.ik.model, self.ik.catch_up_cost, ideal)
            self.iterate(t, previous, (*self.tasks, toward), self.limits, "catch-up", speed)
        self.remember(t, kin.q)
        return ideal

    def first(self, q0: np.ndarray | None, initial: np.ndarray) -> np.ndarray:
        """Frame 0: from ``q0`` (nq,) like any later frame, or converged from ``initial`` without
        a previous frame; returns its ideal."""
        kin = self.kinematics
        if q0 is not None:
            kin.update(q0)
            return self.frame(0, kin.q)
        kin.update(self.body.held(initial, 0))
        solution = self.warm_up()
        self.remember(0, solution)
        return solution


__all__ = ["FrameSolver"]
