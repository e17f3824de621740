"""Velocities and accelerations of a sampled configuration path, smoothed where they are taken.

The free-flyer configuration lives on a Lie group, so the path is first developed onto the tangent
space: ``x[0] = 0``, ``x[t+1] = x[t] + difference(q[t], q[t+1])``, body-frame increments for the
base and plain differences for the joints. Its derivatives are then those of Pinocchio's ``v`` and
``a`` (body-frame twist of the base and its time derivative, joint rates). They come from
Savitzky-Golay filters (a local cubic fitted over ``SMOOTHING_WINDOW_S``, the edges fitted too):
exact for any path that is a cubic over the window, ballistic arcs included, while the noise a
second difference amplifies at 20-30 Hz is averaged out.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from scipy.signal import savgol_filter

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
    dt = 1.0 / fps
    v = savgol_filter(x, w, POLYORDER, deriv=1, delta=dt, axis=0, mode="interp")
    a = savgol_filter(x, w, POLYORDER, deriv=2, delta=dt, axis=0, mode="interp")
    return v, a


def velocities(model: pin.Model, q: np.ndarray, fps: float) -> tuple[np.ndarray, np.ndarray]:
    """(T, nv) velocities and (T, nv) accelerations of the configurations ``q`` (T, nq)."""
    return derivatives(developed(model, q), fps)


__all__ = ["SMOOTHING_WINDOW_S", "derivatives", "developed", "velocities", "window"]
