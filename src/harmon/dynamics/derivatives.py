"""Velocities and accelerations of a sampled configuration path, smoothed where they are taken.

The free-flyer configuration lives on a Lie group, so the path is first developed onto the tangent
space: ``x[0] = 0``, ``x[t+1] = x[t] + difference(q[t], q[t+1])``, body-frame increments for the
base and plain differences for the joints. Its derivatives are then those of Pinocchio's ``v`` and
``a`` (body-frame twist of the base and its time derivative, joint rates). They come from
Savitzky-Golay filters (a local cubic fitted over ``SMOOTHING_WINDOW_S``, the edges fitted too):
exact for any path that is a cubic over the window, ballistic arcs included, while the noise a
second difference amplifies at 20-30 Hz is averaged out.

The filter takes the derivatives of many paths of one length at one rate, so the filters are built
once per window and derivative (``_operators``): the interior is the Savitzky-Golay convolution, the
edges a fixed linear map of the first and last window of samples (the cubic fitted there by least
squares, its derivative evaluated), as ``scipy.signal.savgol_filter(mode="interp")`` computes them.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pinocchio as pin
from scipy.ndimage import convolve1d
from scipy.signal import savgol_coeffs

SMOOTHING_WINDOW_S = 0.2  # [s] span of the local cubic fits
POLYORDER = 3


def developed(model: pin.Model, q: np.ndarray) -> np.ndarray:
    """(T, nv) the path ``q`` (T, nq) unrolled onto the tangent space from its first frame."""
    steps = np.zeros((len(q), model.nv))
    for t in range(1, len(q)):
        steps[t] = pin.difference(model, q[t - 1], q[t])
    return np.cumsum(steps, axis=0)


def window(fps: float, frames: int) -> int:
    """The odd window [frames] of the fits at ``fps`` for a path of ``frames`` samples (0: too short)."""
    w = max(POLYORDER + 2, int(round(SMOOTHING_WINDOW_S * fps)) | 1)
    w = min(w, frames if frames % 2 else frames - 1)
    return w if w > POLYORDER else 0


def derivatives(x: np.ndarray, fps: float) -> tuple[np.ndarray, np.ndarray]:
    """First and second time derivatives (T, D) of the samples ``x`` (T, D) at ``fps`` [Hz]."""
    w = window(fps, len(x))
    if w == 0:
        return np.zeros_like(x), np.zeros_like(x)
    x = np.asarray(x, dtype=float)
    dt = 1.0 / fps
    return _smoothed(x, w, 1, dt), _smoothed(x, w, 2, dt)


@cache
def _operators(w: int, deriv: int, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The filter of the ``deriv``-th derivative over windows of ``w`` samples ``dt`` [s] apart: its
    convolution coefficients (w,), and the maps (w // 2, w) from the first and from the last ``w``
    samples to the derivative at the first and last ``w // 2`` samples (per sample step^deriv)."""
    coeffs = savgol_coeffs(w, POLYORDER, deriv=deriv, delta=dt)
    centre = (w - 1) / 2.0  # the cubic in samples from the window's middle: a better conditioned fit
    fit = np.linalg.pinv(np.vander(np.arange(w) - centre, POLYORDER + 1, increasing=True))  # (p + 1, w)
    powers = np.arange(POLYORDER + 1)
    # (p + 1,) d^n/dt^n t^k = k! / (k - n)! t^(k - n)
    factor = np.array([np.prod(np.arange(k - deriv + 1, k + 1)) for k in powers], dtype=float)

    def at(t: np.ndarray) -> np.ndarray:  # (len(t), p + 1) the derivative of each power at ``t``
        return factor * np.where(powers >= deriv, t[:, None] ** np.maximum(powers - deriv, 0), 0.0)

    half = w // 2
    return coeffs, at(np.arange(half) - centre) @ fit, at(np.arange(w - half, w) - centre) @ fit


def _smoothed(x: np.ndarray, w: int, deriv: int, dt: float) -> np.ndarray:
    """(T, D) the ``deriv``-th derivative of the samples ``x`` (T, D) taken ``dt`` [s] apart."""
    coeffs, first, last = _operators(w, deriv, dt)
    y = convolve1d(x, coeffs, axis=0, mode="constant")
    scale = dt**deriv
    y[: w // 2] = (first @ x[:w]) / scale
    y[len(x) - w // 2 :] = (last @ x[len(x) - w :]) / scale
    return y


def velocities(model: pin.Model, q: np.ndarray, fps: float) -> tuple[np.ndarray, np.ndarray]:
    """(T, nv) velocities and (T, nv) accelerations of the configurations ``q`` (T, nq)."""
    return derivatives(developed(model, q), fps)


__all__ = ["SMOOTHING_WINDOW_S", "derivatives", "developed", "velocities", "window"]
