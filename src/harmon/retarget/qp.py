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
    rows = np.zeros((0, n)) if rows is None else rows
    bound = np.zeros(0) if bound is None else bound
    upper_all = np.minimum(np.concatenate([upper, bound]), INFINITY)
    lower_all = np.maximum(np.concatenate([lower, np.full(len(bound), -INFINITY)]), -INFINITY)
    sense = np.zeros(n + len(bound), dtype=np.intc)
    x, _, flag, _ = daqp.solve(
        np.ascontiguousarray(hessian),
        np.ascontiguousarray(linear),
        np.ascontiguousarray(rows),
        upper_all,
        lower_all,
        sense,
    )
    if flag < 0:
        raise QpError(int(flag))
    return np.asarray(x)


__all__ = ["QpError", "solve_qp"]
