"""Wrist displacements at the sampled frames become smooth per-frame offsets of the IK targets.

A wrist's motion "starts" at the first frame where its hand is farther than
``ACTIVE_DISTANCE`` (5 cm) from where it was at frame 0 and "returns" at the last such frame; a
hand that never leaves its start is taken to start at frame 0 and return at the last frame. The
offset is zero outside that window and at its ends (unless the hand is still away at the last
frame, where the last sampled offset holds), passes through the commanded displacement at every
sampled frame inside it, and follows a monotone cubic (PCHIP) in between: smooth, and never
beyond what was commanded.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import PchipInterpolator

from harmon.agents.observation import ACTIVE_DISTANCE, SIDES, Observation


def offset_curve(side: str, sampled_offsets: np.ndarray, obs: Observation) -> np.ndarray:
    """(T, 3) [m] world offset of one wrist from its (N, 3) offsets at the sampled frames."""
    n = obs.num_frames
    out = np.zeros((n, 3))
    if not np.any(np.abs(sampled_offsets) > 1e-9):
        return out
    window = obs.active_window(side)
    start, end = window if window is not None else (0, n - 1)
    still_away = window is not None and obs.deviation[side][-1] > ACTIVE_DISTANCE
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
    keep = np.concatenate([np.diff(frames) > 0, [True]])  # a repeated frame keeps its last value
    frames = [f for f, k in zip(frames, keep) if k]
    values = [v for v, k in zip(values, keep) if k]
    if len(frames) < 2:
        return out
    t = np.arange(n, dtype=float)
    inside = (t >= start) & (t <= end)
    out[inside] = PchipInterpolator(np.array(frames), np.array(values), axis=0)(t[inside])
    if still_away:
        out[t > end] = values[-1]
    return out


def offset_curves(sampled: dict[str, np.ndarray], obs: Observation) -> dict[str, np.ndarray]:
    """side -> (T, 3) [m] world offsets for every wrist with a non-zero command."""
    return {side: offset_curve(side, sampled[side], obs) for side in SIDES if side in sampled}
