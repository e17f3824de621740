"""ZMP preview control on the cart-table model (Kajita et al., ICRA 2003).

The centre of mass moves at a constant height ``z_c`` with the jerk as input. Per horizontal axis,
sampled at ``dt`` with the jerk held over each sample, the state ``x = (c, c', c'')`` evolves as

    x[k+1] = A x[k] + B u[k],   A = [[1, dt, dt^2/2], [0, 1, dt], [0, 0, 1]],   B = (dt^3/6, dt^2/2, dt)

and the ZMP of the cart on the table is ``p[k] = C x[k] = c - (z_c / g) c''``. The controller
minimises ``sum Q e[k]^2 + R (u[k] - u[k-1])^2`` with ``e = p - p_ref`` over an infinite horizon,
knowing the reference ``N`` samples ahead. In the form of Katayama et al. (1985) used by Kajita, the
augmented state ``(sum of e, x[k] - x[k-1])`` gives, from the discrete algebraic Riccati equation,

    u[k] = -G_i sum_{i<=k} e[i] - G_x x[k] - sum_{j=1..N} G_p[j] p_ref[k+j]

The model is linear, so it applies as well to a correction of an existing path (a reference of ZMP
errors to remove, a state starting at zero), which is how the dynamics filter uses it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.linalg import solve_discrete_are

GRAVITY = 9.81  # [m/s^2]


@dataclass(frozen=True)
class PreviewGains:
    """Gains of one preview controller: a sample time, a CoM height, a preview length."""

    dt: float  # [s]
    z_c: float  # [m] CoM height of the cart-table model
    a: np.ndarray  # (3, 3) state transition
    b: np.ndarray  # (3,) jerk input
    c: np.ndarray  # (3,) ZMP output
    g_i: float  # integral gain on the summed ZMP error
    g_x: np.ndarray  # (3,) state feedback
    g_p: np.ndarray  # (N,) gains on the reference 1..N samples ahead


@lru_cache(maxsize=64)
def preview_gains(dt: float, z_c: float, preview: int, q: float = 1.0, r: float = 1e-6) -> PreviewGains:
    """The controller of Kajita et al. for sample time ``dt`` [s], height ``z_c`` [m] and ``preview``
    samples of the reference; ``q`` weighs the ZMP error [1/m^2], ``r`` the change of jerk. Cached:
    callers round ``z_c`` so that motions of one robot share their gains."""
    a = np.array([[1.0, dt, dt * dt / 2.0], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    b = np.array([dt**3 / 6.0, dt * dt / 2.0, dt])
    c = np.array([1.0, 0.0, -z_c / GRAVITY])
    # augmented system on (summed error, state increment), input the jerk increment
    aa = np.zeros((4, 4))
    aa[0, 0] = 1.0
    aa[0, 1:] = c @ a
    aa[1:, 1:] = a
    bb = np.r_[c @ b, b][:, None]  # (4, 1)
    qq = np.zeros((4, 4))
    qq[0, 0] = q
    p = solve_discrete_are(aa, bb, qq, np.array([[r]]))
    s = r + float((bb.T @ p @ bb)[0, 0])
    k = (bb.T @ p @ aa).ravel() / s  # (4,)
    closed = aa - bb @ k[None, :]
    ident = np.array([1.0, 0.0, 0.0, 0.0])
    x = -closed.T @ p @ ident  # (4,)
    g_p = np.empty(preview)
    g_p[0] = -k[0]
    for j in range(1, preview):
        g_p[j] = float((bb.T @ x)[0]) / s
        x = closed.T @ x
    return PreviewGains(dt=dt, z_c=z_c, a=a, b=b, c=c, g_i=float(k[0]), g_x=k[1:].copy(), g_p=g_p)


def track(gains: PreviewGains, reference: np.ndarray, start: np.ndarray | None = None) -> np.ndarray:
    """(T, D, 3) CoM states ``(c, c', c'')`` tracking the ZMP ``reference`` (T, D) [m], one axis per
    column; ``start`` (D,) is the initial CoM (default the first reference), at rest."""
    ref = np.asarray(reference, dtype=float)
    if ref.ndim == 1:
        ref = ref[:, None]
    n, dims = ref.shape
    depth = len(gains.g_p)
    ahead = np.concatenate([ref[1:], np.repeat(ref[-1:], depth, axis=0)])  # the last value held beyond the end
    # the preview term of every sample at once: sum_j G_p[j] p_ref[k + j], j = 1..N
    preview = np.stack([np.correlate(ahead[:, d], gains.g_p, mode="valid")[:n] for d in range(dims)], axis=1)
    a, b, c = gains.a, gains.b, gains.c
    out = np.empty((n, dims, 3))
    first = ref[0] if start is None else np.asarray(start, dtype=float)
    for d in range(dims):  # plain floats: a few hundred steps of a 3-state recurrence
        x0, x1, x2, summed = float(first[d]), 0.0, 0.0, 0.0
        for k in range(n):
            out[k, d] = (x0, x1, x2)
            summed += c[0] * x0 + c[2] * x2 - ref[k, d]
            u = -gains.g_i * summed - (gains.g_x[0] * x0 + gains.g_x[1] * x1 + gains.g_x[2] * x2) - preview[k, d]
            x0, x1, x2 = (
                x0 + a[0, 1] * x1 + a[0, 2] * x2 + b[0] * u,
                x1 + a[1, 2] * x2 + b[1] * u,
                x2 + b[2] * u,
            )
    return out


__all__ = ["GRAVITY", "PreviewGains", "preview_gains", "track"]
