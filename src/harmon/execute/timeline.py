"""One execution clock for locomotion and upper body, slowed down where the motion is too fast.

A motion is played on the control clock ``tau_k = k / rate``. Where the motion needs more speed
than the robot allows (walking too fast, an arm swinging past its velocity limit), the clock is
slowed: the motion time ``s`` advances by ``1 / scale`` per second of execution time. Both the
locomotion commands and the upper-body targets sample the motion at the same ``s(tau_k)``, so
they stay in step. The factor changes gradually (moving maximum over a window, then smoothing)
so that the slow-down itself does not jerk.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d, maximum_filter1d

from harmon.errors import InputError


@dataclass(frozen=True)
class Timeline:
    """Control ticks and the motion time each one plays."""

    rate: float  # [Hz] control rate
    motion_time: np.ndarray  # (N,) [s] motion time played at tick k, non-decreasing
    scale: np.ndarray  # (N,) [-] slow-down factor d(tau)/d(s) >= 1 at tick k
    motion_duration: float  # [s] duration of the source motion

    @property
    def num_ticks(self) -> int:
        return int(self.motion_time.shape[0])

    @property
    def dt(self) -> float:
        """[s] control period."""
        return 1.0 / self.rate

    @property
    def times(self) -> np.ndarray:
        """(N,) [s] execution time of each tick."""
        return np.arange(self.num_ticks) / self.rate

    @property
    def duration(self) -> float:
        """[s] execution time from the first to the last tick."""
        return (self.num_ticks - 1) / self.rate

    @property
    def stretched(self) -> bool:
        return bool(np.any(self.scale > 1.0 + 1e-6))

    def summary(self) -> dict:
        return {
            "rate_hz": self.rate,
            "ticks": self.num_ticks,
            "motion_duration_s": round(self.motion_duration, 4),
            "execution_duration_s": round(self.duration, 4),
            "max_slowdown": round(float(self.scale.max()), 4),
        }


def uniform_timeline(duration: float, rate: float) -> Timeline:
    """Ticks at ``rate`` over ``duration`` seconds of motion, no slow-down."""
    return build_timeline(duration, rate, np.ones(1), max_scale=1.0)


def build_timeline(
    duration: float,
    rate: float,
    required: np.ndarray,
    *,
    max_scale: float = 4.0,
    window_s: float = 0.5,  # [s] width of the moving maximum that spreads a slow-down
) -> Timeline:
    """A timeline that slows the motion by at least ``required`` (capped at ``max_scale``).

    ``required`` (M,) [-] is the slow-down needed at motion times ``linspace(0, duration, M)``;
    values <= 1 mean the motion may play at its own speed.
    """
    if not (np.isfinite(rate) and rate > 0):
        raise InputError("control rate", f"must be a positive number of Hz, got {rate}")
    if not (np.isfinite(duration) and duration >= 0):
        raise InputError("motion", f"duration must be non-negative, got {duration}")
    rate = float(rate)
    m = max(int(np.ceil(duration * rate * 4)) + 1, 2)  # fine grid over motion time
    s = np.linspace(0.0, duration, m)  # (M,) [s]
    req = np.asarray(required, dtype=np.float64).ravel()
    req = np.where(np.isfinite(req), req, max_scale)
    if req.size != m:
        req = np.interp(s, np.linspace(0.0, duration, max(req.size, 1)), req) if req.size > 1 else np.full(m, req[0])
    k = np.clip(req, 1.0, max_scale)
    if np.any(k > 1.0) and duration > 0:
        ds = duration / (m - 1)
        width = max(int(round(0.5 * window_s / ds)), 1)  # half-width of the window in samples
        k = maximum_filter1d(k, size=2 * width + 1, mode="nearest")
        k = gaussian_filter1d(k, sigma=width / 2.0, mode="nearest")
        k = np.clip(k, 1.0, max_scale)
    # execution time as a function of motion time: tau(s) = integral of k ds
    tau = np.concatenate([[0.0], np.cumsum(0.5 * (k[1:] + k[:-1]) * np.diff(s))])
    n = int(round(tau[-1] * rate)) + 1
    ticks = np.arange(n) / rate
    motion_time = np.clip(np.interp(ticks, tau, s), 0.0, duration)
    if n > 1:
        motion_time[-1] = duration
    scale = np.interp(motion_time, s, k)
    return Timeline(rate=rate, motion_time=motion_time, scale=scale, motion_duration=float(duration))
