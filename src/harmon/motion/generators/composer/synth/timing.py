"""Timing curves: minimum-jerk transitions, envelopes, keyframes and direction interpolation."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from harmon.geometry import unit


def minjerk(x: np.ndarray | float) -> np.ndarray:
    """Minimum-jerk profile 10x^3 - 15x^4 + 6x^5 on [0, 1] (clipped): zero speed and acceleration at both ends."""
    x = np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0)
    return x * x * x * (10.0 + x * (-15.0 + 6.0 * x))


def ramp(t: np.ndarray, t0: float, t1: float) -> np.ndarray:
    """(T,) 0 before ``t0``, 1 after ``t1``, minimum-jerk between."""
    if t1 <= t0:
        return (np.asarray(t) >= t0).astype(np.float64)
    return minjerk((np.asarray(t) - t0) / (t1 - t0))


def envelope(t: np.ndarray, t0: float, t1: float, rise: float, fall: float | None = None) -> np.ndarray:
    """(T,) 0 outside [t0, t1], 1 inside after a ``rise`` [s] and before a ``fall`` [s]."""
    fall = rise if fall is None else fall
    span = max(t1 - t0, 1e-6)
    if rise + fall > span:
        k = span / (rise + fall)
        rise, fall = rise * k, fall * k
    return ramp(t, t0, t0 + rise) * (1.0 - ramp(t, t1 - fall, t1))


def keys(t: np.ndarray, times: Sequence[float], values: Sequence) -> np.ndarray:
    """(T, ...) piecewise minimum-jerk interpolation through keyframes, held outside them.

    ``values`` holds scalars or equal-shaped arrays; ``times`` must be non-decreasing.
    """
    t = np.asarray(t, dtype=np.float64)
    v = np.asarray(values, dtype=np.float64)
    tk = np.asarray(times, dtype=np.float64)
    idx = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, len(tk) - 1)
    nxt = np.minimum(idx + 1, len(tk) - 1)
    span = tk[nxt] - tk[idx]
    frac = np.where(span > 1e-9, (t - tk[idx]) / np.where(span > 1e-9, span, 1.0), 0.0)
    s = minjerk(frac)
    s = s.reshape(s.shape + (1,) * (v.ndim - 1))
    return v[idx] + (v[nxt] - v[idx]) * s


def slerp(a: np.ndarray, b: np.ndarray, w: np.ndarray) -> np.ndarray:
    """(..., 3) unit directions between unit ``a`` and ``b`` at weights ``w`` (...,) along the great circle."""
    a = unit(np.asarray(a, dtype=np.float64))
    b = unit(np.asarray(b, dtype=np.float64))
    w = np.asarray(w, dtype=np.float64)[..., None]
    dot = np.clip(np.sum(a * b, axis=-1, keepdims=True), -1.0, 1.0)
    omega = np.arccos(dot)
    sin_o = np.sin(omega)
    near = sin_o < 1e-4
    safe = np.where(near, 1.0, sin_o)
    wa = np.where(near, 1.0 - w, np.sin((1.0 - w) * omega) / safe)
    wb = np.where(near, w, np.sin(w * omega) / safe)
    return unit(wa * a + wb * b)


def direction_keys(t: np.ndarray, times: Sequence[float], dirs: Sequence) -> np.ndarray:
    """(T, 3) unit directions through keyframe directions, minimum-jerk slerp between keys."""
    t = np.asarray(t, dtype=np.float64)
    d = unit(np.asarray(dirs, dtype=np.float64))
    tk = np.asarray(times, dtype=np.float64)
    idx = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, len(tk) - 1)
    nxt = np.minimum(idx + 1, len(tk) - 1)
    span = tk[nxt] - tk[idx]
    frac = np.where(span > 1e-9, (t - tk[idx]) / np.where(span > 1e-9, span, 1.0), 0.0)
    return slerp(d[idx], d[nxt], minjerk(frac))


def cosine_series(t: np.ndarray, times: Sequence[float], values: Sequence[float]) -> np.ndarray:
    """(T,) half-cosine interpolation through (time, value) points, held outside them."""
    t = np.asarray(t, dtype=np.float64)
    tk = np.asarray(times, dtype=np.float64)
    vk = np.asarray(values, dtype=np.float64)
    if len(tk) == 0:
        return np.zeros_like(t)
    idx = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, len(tk) - 1)
    nxt = np.minimum(idx + 1, len(tk) - 1)
    span = tk[nxt] - tk[idx]
    frac = np.clip(np.where(span > 1e-9, (t - tk[idx]) / np.where(span > 1e-9, span, 1.0), 0.0), 0, 1)
    s = 0.5 - 0.5 * np.cos(np.pi * frac)
    return vk[idx] + (vk[nxt] - vk[idx]) * s


def smooth_noise(t: np.ndarray, rng: np.random.Generator, freq: float, amplitude: float) -> np.ndarray:
    """(T,) a gentle quasi-periodic signal (three sinusoids around ``freq`` [Hz], random phases)."""
    out = np.zeros_like(np.asarray(t, dtype=np.float64))
    for k, f in enumerate((freq, freq * 1.618, freq * 0.57)):
        out += np.sin(2 * np.pi * f * t + rng.uniform(0, 2 * np.pi)) / (k + 1)
    return amplitude * out / 1.83


def gaussian_smooth(x: np.ndarray, sigma: float) -> np.ndarray:
    """Smooth along axis 0 with a Gaussian of ``sigma`` frames (edges held)."""
    if sigma <= 0 or x.shape[0] < 3:
        return x
    radius = int(3 * sigma)
    k = np.exp(-0.5 * (np.arange(-radius, radius + 1) / sigma) ** 2)
    k /= k.sum()
    pad = [(radius, radius)] + [(0, 0)] * (x.ndim - 1)
    xp = np.pad(x, pad, mode="edge")
    out = np.zeros_like(x, dtype=np.float64)
    for i, w in enumerate(k):
        out += w * xp[i : i + x.shape[0]]
    return out
