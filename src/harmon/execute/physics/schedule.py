"""The contact schedule of a standing motion: which feet it has on the floor, tick by tick.

A foot is down while the lowest point of its sole is within ``contact_height`` of the floor.
Phases shorter than ``min_phase_s`` (a foot skimming the floor, a sole grazing it) merge into their
neighbours. A flight phase (both feet up, a jump) is not something the controller can launch; both
feet stay down there and the report counts it as a departure.
"""

from __future__ import annotations

import itertools

import numpy as np


def _runs(values: np.ndarray) -> list[tuple[int, int]]:
    """[(start, end)) of the runs of equal values."""
    edges = np.flatnonzero(np.diff(values.astype(int))) + 1
    bounds = [0, *edges.tolist(), len(values)]
    return list(itertools.pairwise(bounds))


def _merge_short(down: np.ndarray, shortest: int) -> np.ndarray:
    """``down`` (N,) with inner runs shorter than ``shortest`` ticks flipped (the shortest first)."""
    out = down.copy()
    while True:
        runs = [(a, b) for a, b in _runs(out) if a > 0 and b < len(out) and b - a < shortest]
        if not runs:
            return out
        a, b = min(runs, key=lambda r: r[1] - r[0])
        out[a:b] = not out[a]


def contact_schedule(heights: np.ndarray, rate: float, contact_height: float, min_phase_s: float) -> np.ndarray:
    """(N, 2) bool: left / right foot down, from sole heights (N, 2) [m] at ``rate`` [Hz]."""
    down = np.asarray(heights) <= contact_height
    shortest = max(int(round(min_phase_s * rate)), 1)
    out = np.column_stack([_merge_short(down[:, side], shortest) for side in range(2)])
    flight = ~out.any(axis=1)
    out[flight] = True
    return out


def flight_share(heights: np.ndarray, contact_height: float) -> float:
    """Share of ticks where the motion has both soles off the floor."""
    return float(np.mean(np.all(np.asarray(heights) > contact_height, axis=1)))
