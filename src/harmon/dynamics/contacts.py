"""Which soles touch the floor, frame by frame, detected from the robot's own feet.

A sole comes into contact when its lowest point is within ``ON_HEIGHT`` of the floor and its centre
moves slower than ``ON_SPEED``; it stays in contact until the lowest point rises above
``OFF_HEIGHT`` or the centre moves faster than ``OFF_SPEED``. The gap between the two thresholds
(hysteresis) keeps a sole resting on the floor from flickering in and out of contact with the
millimetres of noise of a retargeted foot. The points that can push are the sole's corners within
``CORNER_BAND`` of its lowest corner: all four for a flat sole, the toe or the heel edge for a
tilted one.
"""

from __future__ import annotations

import numpy as np

ON_HEIGHT = 0.005  # [m] a sole this close to the floor ...
ON_SPEED = 0.3  # [m/s] ... and this slow comes into contact
OFF_HEIGHT = 0.01  # [m] a sole in contact leaves it above this height ...
OFF_SPEED = 0.6  # [m/s] ... or faster than this
CORNER_BAND = 0.01  # [m] corners this close to the sole's lowest one carry load


def hysteresis(height: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """(T,) bool contact of one sole from its lowest point's height (T,) [m] and its speed (T,) [m/s]."""
    on = (height <= ON_HEIGHT) & (speed <= ON_SPEED)
    off = (height > OFF_HEIGHT) | (speed > OFF_SPEED)
    out = np.zeros(len(height), dtype=bool)
    state = False
    for t in range(len(height)):
        state = (not off[t]) if state else bool(on[t])
        out[t] = state
    return out


def detect_contacts(height: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """(T, S) bool contact of every sole from heights (T, S) [m] and horizontal speeds (T, S) [m/s]."""
    return np.stack([hysteresis(height[:, s], speed[:, s]) for s in range(height.shape[1])], axis=1)


def loaded_corners(corners: np.ndarray, contact: np.ndarray) -> np.ndarray:
    """(T, S, 4) bool: the corners (T, S, 4, 3) [m] of soles in contact (T, S) that can carry load."""
    z = corners[..., 2]
    return contact[..., None] & (z <= z.min(axis=-1, keepdims=True) + CORNER_BAND)


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(start, end) of every run of True in ``mask`` (T,), end exclusive."""
    edges = np.diff(np.concatenate([[0], np.asarray(mask, dtype=np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1).tolist(), np.flatnonzero(edges == -1).tolist(), strict=True))


__all__ = [
    "CORNER_BAND",
    "OFF_HEIGHT",
    "OFF_SPEED",
    "ON_HEIGHT",
    "ON_SPEED",
    "detect_contacts",
    "hysteresis",
    "loaded_corners",
    "runs",
]
