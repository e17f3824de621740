"""One IK step's quadratic program and the backends that solve it.

    minimise 1/2 dq^T H dq + c^T dq   subject to   lower <= dq <= upper,   G dq <= h

``daqp`` is built in and called directly: box bounds go to DAQP as simple bounds (cheaper than
rows), infinite bounds become DAQP's 1e30. Any other name is a backend of ``qpsolvers`` (the ``qp``
extra: ``pip install "harmon[qp]"`` and the solver's own package, e.g. ``clarabel`` or ``osqp``),
available when qpsolvers finds it installed.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from functools import cache

import daqp
import numpy as np

from harmon.errors import HarmonError

BUILT_IN = "daqp"
INFINITY = 1e30  # DAQP's "no bound"
EXIT_FLAGS = {
    -1: "infeasible",
    -2: "cycling",
    -3: "unbounded",
    -4: "iteration limit",
    -5: "nonconvex",
    -6: "overdetermined initial active set",
}

_NO_ROWS: dict[int, np.ndarray] = {}  # an empty (0, n) constraint matrix per problem size


class QpError(HarmonError):
    """The QP backend found no solution; ``flag`` is DAQP's exit flag (None for other backends)."""

    def __init__(self, solver: str, reason: str, flag: int | None = None) -> None:
        self.solver = solver
        self.reason = reason
        self.flag = flag
        super().__init__(f"{solver} {reason}")

    @classmethod
    def daqp(cls, flag: int) -> QpError:
        return cls(BUILT_IN, f"exit flag {flag} ({EXIT_FLAGS.get(flag, 'unknown')})", flag)


@dataclass(frozen=True)
class QpProblem:
    """One step's QP, as the solver was given it (an ``IkFailure`` carries the one that failed)."""

    hessian: np.ndarray  # (n, n) H
    linear: np.ndarray  # (n,) c
    lower: np.ndarray  # (n,) bounds on dq, -inf where none
    upper: np.ndarray  # (n,)
    rows: np.ndarray  # (m, n) G
    bound: np.ndarray  # (m,) h
    owners: tuple[tuple[str, int], ...] = ()  # (limit, its number of rows), in row order

    @property
    def size(self) -> int:
        return len(self.linear)

    def blocks(self) -> list[tuple[str, slice]]:
        """(limit, its rows) for every limit that gave rows."""
        out, start = [], 0
        for name, count in self.owners:
            out.append((name, slice(start, start + count)))
            start += count
        return out

    def with_rows(self, rows: slice) -> QpProblem:
        """The same objective and bounds with only some of the rows."""
        return QpProblem(self.hessian, self.linear, self.lower, self.upper, self.rows[rows], self.bound[rows])

    def summary(self) -> str:
        """One line: variables, bounded ones, rows per limit, the most violated row at dq = 0."""
        bounded = int(np.sum(np.isfinite(self.lower) | np.isfinite(self.upper)))
        rows = ", ".join(f"{name} {count}" for name, count in self.owners) or "none"
        worst = f"; least h {float(self.bound.min()):.4g}" if len(self.bound) else ""
        return f"{self.size} variables, {bounded} bounded, rows: {rows}{worst}"


@cache
def available_solvers() -> tuple[str, ...]:
    """Names ``IkConfig.solver`` accepts: daqp, and the backends qpsolvers finds installed."""
    try:
        import qpsolvers
    except ImportError:
        return (BUILT_IN,)
    return tuple(dict.fromkeys([BUILT_IN, *qpsolvers.available_solvers]))


def solve_qp(problem: QpProblem, solver: str = BUILT_IN) -> np.ndarray:
    """(n,) the minimiser; raises ``QpError`` when the backend reports a failure."""
    if solver == BUILT_IN:
        return _daqp(problem)
    return _qpsolvers(problem, solver)


def _daqp(problem: QpProblem) -> np.ndarray:
    n, m = problem.size, len(problem.bound)
    upper_all = np.empty(n + m)
    lower_all = np.full(n + m, -INFINITY)
    np.minimum(problem.upper, INFINITY, out=upper_all[:n])
    np.maximum(problem.lower, -INFINITY, out=lower_all[:n])
    if m:
        upper_all[n:] = problem.bound
    x, _, flag, _ = daqp.solve(
        np.ascontiguousarray(problem.hessian),
        np.ascontiguousarray(problem.linear),
        np.ascontiguousarray(problem.rows) if m else _NO_ROWS.setdefault(n, np.zeros((0, n))),
        upper_all,
        lower_all,
        np.zeros(n + m, dtype=np.intc),
    )
    if flag < 0:
        raise QpError.daqp(int(flag))
    return np.asarray(x)


def _qpsolvers(problem: QpProblem, solver: str) -> np.ndarray:
    import qpsolvers

    m = len(problem.bound)
    with warnings.catch_warnings():  # sparse-conversion advice for backends that want CSC matrices
        warnings.simplefilter("ignore")
        x = qpsolvers.solve_qp(
            problem.hessian,
            problem.linear,
            problem.rows if m else None,
            problem.bound if m else None,
            lb=problem.lower,
            ub=problem.upper,
            solver=solver,
        )
    if x is None:
        raise QpError(solver, "found no solution")
    return np.asarray(x)


def infeasible_limits(problem: QpProblem, solver: str = BUILT_IN) -> tuple[str, ...]:
    """Limits whose rows alone, with the bounds, leave the QP without a solution (empty when none
    does on its own: then only their combination fails, or the bounds themselves)."""
    out = []
    for name, rows in problem.blocks():
        try:
            solve_qp(problem.with_rows(rows), solver)
        except QpError:
            out.append(name)
    return tuple(out)


__all__ = ["BUILT_IN", "QpError", "QpProblem", "available_solvers", "infeasible_limits", "solve_qp"]
