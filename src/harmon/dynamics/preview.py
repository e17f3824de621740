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
from scipy.signal import lfilter, ss2tf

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
    # the closed loop as transfer functions from the reference and from the preview term to the
    # CoM's position, velocity and acceleration: numerators (2, 3, 5), denominator (5,)
    num: np.ndarray
    den: np.ndarray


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
    num, den = _closed_loop(a, b, c, float(k[0]), k[1:])
    return PreviewGains(dt=dt, z_c=z_c, a=a, b=b, c=c, g_i=float(k[0]), g_x=k[1:].copy(), g_p=g_p, num=num, den=den)


def _closed_loop(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, g_i: float, g_x: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The controlled cart as transfer functions. With ``s`` the ZMP errors summed before sample k,
    the state ``(x, s)`` evolves by ``M`` under the inputs (reference, preview term) through ``N``:
    ``x' = (A - B (g_i c + g_x)) x - B g_i s + B g_i p_ref - B preview``, ``s' = s + c x - p_ref``."""
    m = np.zeros((4, 4))
    m[:3, :3] = a - np.outer(b, g_i * c + g_x)
    m[:3, 3] = -b * g_i
    m[3, :3] = c
    m[3, 3] = 1.0
    n = np.zeros((4, 2))
    n[:3, 0] = b * g_i
    n[:3, 1] = -b
    n[3, 0] = -1.0
    out = np.eye(4)[:3]  # position, velocity, acceleration
    nums = [ss2tf(m, n, out, np.zeros((3, 2)), input=i)[0] for i in range(2)]
    den = ss2tf(m, n, out, np.zeros((3, 2)), input=0)[1]
    return np.stack(nums), den


def track(gains: PreviewGains, reference: np.ndarray, start: np.ndarray | None = None) -> np.ndarray:
    """(T, D, 3) CoM states ``(c, c', c'')`` tracking the ZMP ``reference`` (T, D) [m], one axis per
    column, from rest at ``start`` (D,) (default the first reference).

    The loop runs as linear filters (``scipy.signal.lfilter``) on the deviation from ``start``; the
    preview term of every sample, ``sum_j G_p[j] p_ref[k + j]``, is one correlation."""
    ref = np.asarray(reference, dtype=float)
    if ref.ndim == 1:
        ref = ref[:, None]
    n, dims = ref.shape
    first = ref[0] if start is None else np.asarray(start, dtype=float)
    dev = ref - first
    depth = len(gains.g_p)
    ahead = np.concatenate([dev[1:], np.repeat(dev[-1:], depth, axis=0)])  # the last value held beyond the end
    preview = np.stack([np.correlate(ahead[:, d], gains.g_p, mode="valid")[:n] for d in range(dims)], axis=1)
    out = np.empty((n, dims, 3))
    for k in range(3):
        out[:, :, k] = lfilter(gains.num[0, k], gains.den, dev, axis=0) + lfilter(
            gains.num[1, k], gains.den, preview, axis=0
        )
    out[:, :, 0] += first
    return out


__all__ = ["GRAVITY", "PreviewGains", "preview_gains", "track"]
