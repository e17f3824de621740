"""Where the robot's feet go: contact detection on the human, planted soles, and landings.

A foot is in contact while its ankle is low and slow. Each contact run keeps one horizontal
position and one heading (its mean) at the sole height, so the sole cannot slide. The robot's
sole is flat while a human foot rolls from heel to toe, so near the floor the swinging ankle is
also drawn to the plant it leaves or reaches: its horizontal target blends from the human's
ankle (at ``IkConfig.approach_height`` and above) to the plant (at the floor) with a smoothstep of the
height, whose zero slope at the floor brings the sole down and up without sliding. In the air
the foot's heading turns from the plant it leaves to the plant it reaches: the human's own (the
foot's projection on the floor) is noise while the toes point down. A swinging
sole must also clear the floor (``swing_clearance``): a robot foot pitched toe-down while the
human's foot is high would otherwise scrape its toe along the floor. The thresholds are the
``IkConfig``'s (``stance_*``, ``approach_height``, ``swing_clearance``).
"""

from __future__ import annotations

import itertools

import numpy as np

from harmon.geometry import matrix_heading, rot_z, smoothstep
from harmon.retarget.config import IkConfig


def stance_mask(ankle: np.ndarray, fps: float, config: IkConfig) -> np.ndarray:
    """(T,) bool: the foot whose ankle path is ``ankle`` (T, 3) rests on the floor."""
    vel = np.gradient(ankle[:, :2], axis=0) * fps if len(ankle) > 1 else np.zeros((1, 2))
    speed = np.linalg.norm(vel, axis=-1)
    low = ankle[:, 2] < np.percentile(ankle[:, 2], config.stance_floor_percentile) + config.stance_height
    return (speed < config.stance_speed) & low


def contact_runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(start, end) of every run of True in ``mask`` (T,), end exclusive."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1).tolist(), np.flatnonzero(edges == -1).tolist(), strict=True))


def plant(ankle: np.ndarray, heading: np.ndarray, mask: np.ndarray, sole: float) -> None:
    """In place: each contact run of ``ankle`` (T, 3) [m] and ``heading`` (T, 3, 3) keeps its mean
    horizontal position and mean heading, at the sole height ``sole`` [m]."""
    for start, end in contact_runs(mask):
        ankle[start:end, :2] = ankle[start:end, :2].mean(axis=0)
        ankle[start:end, 2] = sole
        yaw = matrix_heading(heading[start:end])
        heading[start:end] = rot_z(float(np.arctan2(np.sin(yaw).mean(), np.cos(yaw).mean())))


def swing_heading(heading: np.ndarray, mask: np.ndarray) -> None:
    """In place: a swinging foot's heading (T, 3, 3) turns from the plant it leaves to the plant it
    reaches (a smoothstep over the swing), the one plant's before the first or after the last run.
    The human's own foot heading is unreliable in the air: with the toes pointing down the foot's
    projection on the floor shrinks to nothing and its direction swings (a hip yaw jumping 20 deg)."""
    runs = contact_runs(mask)
    if not runs:
        return
    yaw = matrix_heading(heading)  # (T,) [rad]
    n = len(mask)
    heading[: runs[0][0]] = rot_z(np.full(runs[0][0], yaw[runs[0][0]]))
    heading[runs[-1][1] :] = rot_z(np.full(n - runs[-1][1], yaw[runs[-1][1] - 1]))
    for (_, end), (start, _) in itertools.pairwise(runs):
        share = smoothstep((np.arange(end, start) - end + 1.0) / (start - end + 1.0))
        gap = np.angle(np.exp(1j * (yaw[start] - yaw[end - 1])))  # wrapped to (-pi, pi]
        heading[end:start] = rot_z(yaw[end - 1] + share * gap)


def approach(
    ankle: np.ndarray, mask: np.ndarray, sole: float, height: float, ease: float = 0.0, limit: float = np.inf
) -> None:
    """In place: swinging ankle positions (T, 3) less than ``height`` [m] above the sole height drawn
    horizontally towards the plant before them (first half of the swing) or after them (second half).
    Where that leaves the frame next to a plant more than ``limit`` [m] from it (a human foot that
    rises and moves at once), the frames within ``ease`` of the plant are drawn to it as well."""
    runs = contact_runs(mask)
    if not runs:
        return
    n = len(mask)
    # (start, end, plant before, plant after) of every swing
    bounds: list[tuple[int, int, int | None, int | None]] = [(0, runs[0][0], None, runs[0][0])]
    bounds += [(a[1], b[0], a[1] - 1, b[0]) for a, b in itertools.pairwise(runs)]
    bounds.append((runs[-1][1], n, runs[-1][1] - 1, None))
    for start, end, before, after in bounds:
        if end <= start:
            continue
        middle = 0.5 * (start + end)
        frames = np.arange(start, end)
        for part, plant_at in ((frames[frames < middle], before), (frames[frames >= middle], after)):
            if plant_at is None or len(part) == 0:
                continue
            weight = 1.0 - smoothstep((ankle[part, 2] - sole) / height)  # 1 at the floor
            away = np.abs(part - plant_at)  # frames from the plant
            near = int(np.argmin(away))
            step = (1.0 - weight[near]) * np.linalg.norm(ankle[part[near], :2] - ankle[plant_at, :2])
            if ease > 0 and step > limit:  # by the frames from the plant as well: 1 next to it
                weight = np.maximum(weight, 1.0 - smoothstep(away / (ease + 1.0)))
            ankle[part, :2] += weight[:, None] * (ankle[plant_at, :2] - ankle[part, :2])


def swing_clearance(ankle: np.ndarray, sole: float, config: IkConfig) -> np.ndarray:
    """(T,) [m] height the lowest corner of a swinging sole should keep, from its ankle target (T, 3):
    ``swing_clearance`` once the ankle is ``approach_height`` above the sole height, less below."""
    return config.swing_clearance * smoothstep((ankle[:, 2] - sole) / config.approach_height)


__all__ = [
    "approach",
    "contact_runs",
    "plant",
    "stance_mask",
    "swing_clearance",
    "swing_heading",
]
