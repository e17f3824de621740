"""Time-series primitives behind the predicates: runs of a condition and reversal counting.

Durations count samples: a run of n frames at ``fps`` lasts n / fps seconds, and the gap between
two runs lasts (number of false frames) / fps seconds.
"""

from __future__ import annotations

import numpy as np


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Half-open frame ranges [start, stop) where the boolean ``mask`` (T,) is true."""
    mask = np.asarray(mask, dtype=bool)
    padded = np.concatenate([[False], mask, [False]])
    edges = np.flatnonzero(np.diff(padded.astype(np.int8)))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2])]


def merge_runs(spans: list[tuple[int, int]], fps: float, min_gap: float) -> list[tuple[int, int]]:
    """Join consecutive runs separated by less than ``min_gap`` [s] of false frames."""
    merged: list[tuple[int, int]] = []
    for start, stop in spans:
        if merged and (start - merged[-1][1]) / fps < min_gap - 1e-9:
            merged[-1] = (merged[-1][0], stop)
        else:
            merged.append((start, stop))
    return merged


def longest_run(mask: np.ndarray, fps: float) -> float:
    """[s] duration of the longest run of true frames (0 when none)."""
    spans = runs(mask)
    return max(((b - a) / fps for a, b in spans), default=0.0)


def turning_points(values: np.ndarray, min_amplitude: float) -> list[int]:
    """Frames of the alternating extrema of ``values`` (T,) with hysteresis ``min_amplitude``.

    An extremum counts once the signal has moved at least ``min_amplitude`` away from it, and
    it lies at least ``min_amplitude`` from the previous counted extremum (or the opening one),
    so every swing between consecutive returned points is at least ``min_amplitude``. The first
    returned point is where the first qualifying swing starts; every later one is a reversal.
    """
    values = np.asarray(values, dtype=np.float64)
    if values.size == 0:
        return []
    threshold = max(float(min_amplitude), 1e-12)
    lo_i = hi_i = 0
    direction = 0  # +1 rising, -1 falling, 0 not yet decided
    points: list[int] = []
    for i, v in enumerate(values):
        if direction == 0:
            if v < values[lo_i]:
                lo_i = i
            if v > values[hi_i]:
                hi_i = i
            if v - values[lo_i] >= threshold and lo_i < i:
                points, direction, hi_i = [lo_i], 1, i
            elif values[hi_i] - v >= threshold and hi_i < i:
                points, direction, lo_i = [hi_i], -1, i
        elif direction > 0:
            if v > values[hi_i]:
                hi_i = i
            elif values[hi_i] - v >= threshold:
                points.append(hi_i)
                direction, lo_i = -1, i
        else:
            if v < values[lo_i]:
                lo_i = i
            elif v - values[lo_i] >= threshold:
                points.append(lo_i)
                direction, hi_i = 1, i
    return points


def count_reversals(values: np.ndarray, min_amplitude: float) -> int:
    """Direction reversals of ``values`` (T,) whose swings in and out are each >= ``min_amplitude``."""
    return max(len(turning_points(values, min_amplitude)) - 1, 0)
