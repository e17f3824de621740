"""Wrist displacements at the sampled frames become smooth per-frame offsets of the IK targets.

A wrist's motion "starts" at the first frame where its hand is farther than
``ACTIVE_DISTANCE`` (5 cm) from where it was at frame 0 and "returns" at the last such frame; a
hand that never leaves its start is taken to start at frame 0 and return at the last frame. The
offset is zero outside that window and at its ends (unless the hand is still doing its gesture
at the last frame, at least half its largest excursion away, where the last sampled offset
holds), passes through the commanded displacement at every
sampled frame inside it, and moves between these values along minimum-jerk segments (zero
velocity and acceleration at each of them): smooth, and never beyond what was commanded. Where the first (last) commanded frame lies close to the window's
start (end), the ramp begins earlier (ends later) so that it lasts at least ``MIN_RAMP`` and
moves the wrist no faster than ``RAMP_SPEED`` on average.
"""

from __future__ import annotations

import numpy as np

from harmon.agents.observation import SIDES, Observation
from harmon.geometry import smoothstep

MIN_RAMP = 0.4  # [s] shortest ramp of an offset from zero to its commanded value
RAMP_SPEED = 0.6  # [m/s] fastest average ramp


def offset_curve(side: str, sampled_offsets: np.ndarray, obs: Observation) -> np.ndarray:
    """(T, 3) [m] world offset of one wrist from its (N, 3) offsets at the sampled frames."""
    n = obs.num_frames
    out = np.zeros((n, 3))
    if not np.any(np.abs(sampled_offsets) > 1e-9):
        return out
    window = obs.active_window(side)
    start, end = window if window is not None else (0, n - 1)
    still_away = window is not None and bool(obs.engaged(side)[-1])
    frames: list[float] = [float(start)]
    values: list[np.ndarray] = [np.zeros(3)]
    for frame, value in zip(obs.sampled, sampled_offsets):
        if start < frame < end or (still_away and frame == end and frame > start):
            frames.append(float(frame))
            values.append(np.asarray(value, dtype=float))
    if not (still_away and frames[-1] == end):
        frames.append(float(end))
        values.append(values[-1] if still_away else np.zeros(3))
    if len(frames) < 3 and not still_away:
        return out  # no sampled frame inside the window: nothing to move
    fps = obs.fps

    def ramp(value: np.ndarray) -> float:  # [frames]
        return max(MIN_RAMP, float(np.linalg.norm(value)) / RAMP_SPEED) * fps

    frames[0] = max(0.0, min(frames[0], float(np.floor(frames[1] - ramp(values[1])))))
    if not still_away:
        frames[-1] = min(n - 1.0, max(frames[-1], float(np.ceil(frames[-2] + ramp(values[-2])))))
    keep = np.concatenate([np.diff(frames) > 0, [True]])  # a repeated frame keeps its last value
    frames = [f for f, k in zip(frames, keep) if k]
    values = [v for v, k in zip(values, keep) if k]
    if len(frames) < 2:
        return out
    t = np.arange(n, dtype=float)
    for (f0, v0), (f1, v1) in zip(zip(frames, values), zip(frames[1:], values[1:])):
        seg = (t >= f0) & (t <= f1)
        out[seg] = v0 + (v1 - v0) * smoothstep((t[seg] - f0) / (f1 - f0))[:, None]
    if still_away:
        out[t > end] = values[-1]
    return out


def offset_curves(sampled: dict[str, np.ndarray], obs: Observation) -> dict[str, np.ndarray]:
    """side -> (T, 3) [m] world offsets for every wrist with a non-zero command."""
    return {side: offset_curve(side, sampled[side], obs) for side in SIDES if side in sampled}
