"""One IK step's quadratic program, solved with DAQP.

    minimise 1/2 dq^T H dq + c^T dq   subject to   lower <= dq <= upper,   G dq <= h

Box bounds go to DAQP as simple bounds (cheaper than rows); infinite bounds become DAQP's 1e30.
"""

from __future__ import annotations

import daqp
import numpy as np

from harmon.errors import HarmonError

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
    """DAQP found no solution; ``flag`` is its exit flag."""

    def __init__(self, flag: int) -> None:
        self.flag = flag
        super().__init__(f"DAQP exit flag {flag} ({EXIT_FLAGS.get(flag, 'unknown')})")


def solve_qp(
    hessian: np.ndarray,  # (n, n)
    linear: np.ndarray,  # (n,)
    lower: np.ndarray,  # (n,)
    upper: np.ndarray,  # (n,)
    rows: np.ndarray | None = None,  # (m, n) G
    bound: np.ndarray | None = None,  # (m,) h
) -> np.ndarray:
    """(n,) the minimiser; raises ``QpError`` when DAQP reports a failure."""
    n = len(linear)
    m = 0 if bound is None else len(bound)
    upper_all = np.empty(n + m)
    lower_all = np.full(n + m, -INFINITY)
    np.minimum(upper, INFINITY, out=upper_all[:n])
    np.maximum(lower, -INFINITY, out=lower_all[:n])
    if m:
        upper_all[n:] = bound
    x, _, flag, _ = daqp.solve(
        np.ascontiguousarray(hessian),
        np.ascontiguousarray(linear),
        np.ascontiguousarray(rows) if m else _NO_ROWS.setdefault(n, np.zeros((0, n))),
        upper_all,
        lower_all,
        np.zeros(n + m, dtype=np.intc),
    )
    if flag < 0:
        raise QpError(int(flag))
    return np.asarray(x)


__all__ = ["QpError", "solve_qp"]
