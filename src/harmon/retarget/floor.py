"""Putting the robot's soles on the floor after IK."""

from __future__ import annotations

import numpy as np

from harmon.robots.model import RobotModel
from harmon.robots.soles import lowest_point


def sole_corner_offsets(robot: RobotModel) -> np.ndarray:
    """(4, 3) [m] the sole's corners in the foot frame."""
    return robot.spec.sole.corners()


def sole_corners(robot: RobotModel, foot_pos: np.ndarray, foot_rot: np.ndarray) -> np.ndarray:
    """(T, 4, 3) [m] world positions of the sole's corners for foot frames (T, 3), (T, 3, 3)."""
    local = sole_corner_offsets(robot)
    return foot_pos[:, None, :] + np.einsum("tij,kj->tki", foot_rot, local)


def lowest_sole(robot: RobotModel, link: str, foot_pos: np.ndarray, foot_rot: np.ndarray) -> np.ndarray:
    """(T,) [m] height above the floor of the lowest point of the foot ``link`` (its collision shapes)."""
    return lowest_point(robot, link, foot_pos, foot_rot)


def contact_offsets(
    sole_left: np.ndarray,
    sole_right: np.ndarray,
    stance: dict[str, np.ndarray],
    fps: float,
    grounded: np.ndarray | None,
    smoothing: float,
) -> np.ndarray:
    """(T,) [m] height to subtract from the root so the soles in contact touch the floor.

    Frames with a foot in contact bring its lowest corner to z = 0, and so do the ``grounded`` (T,)
    frames (where a floating human was lowered: the lower foot stands); frames in flight only remove
    penetration. Smoothed by a moving average over ``smoothing`` [s].
    """
    both = np.stack([sole_left, sole_right], axis=1)  # (T, 2)
    contact = np.stack([stance["left"], stance["right"]], axis=1)
    lowest = both.min(axis=1)
    in_contact = np.where(contact, both, np.inf).min(axis=1)
    flight = np.minimum(lowest, 0.0) if grounded is None else np.where(grounded, lowest, np.minimum(lowest, 0.0))
    offset = np.where(contact.any(axis=1), in_contact, flight)
    width = max(1, int(round(smoothing * fps)))
    if width > 1 and len(offset) > width:
        kernel = np.ones(width) / width
        padded = np.pad(offset, (width // 2, width - 1 - width // 2), mode="edge")
        offset = np.convolve(padded, kernel, mode="valid")
    return offset


def swing_penetration(sole: np.ndarray, offset: np.ndarray, stance: np.ndarray) -> np.ndarray:
    """(T,) [m] how far a foot not in contact would sink below the floor after ``offset``."""
    return np.where(stance, 0.0, np.maximum(offset - sole, 0.0))


def floor_offsets(
    sole_left: np.ndarray,
    sole_right: np.ndarray,
    stance: dict[str, np.ndarray],
    fps: float,
    grounded: np.ndarray | None,
    smoothing: float,
) -> np.ndarray:
    """(T,) [m] contact offsets, then any remaining penetration removed exactly."""
    offset = contact_offsets(sole_left, sole_right, stance, fps, grounded, smoothing)
    lowest = np.minimum(sole_left, sole_right)
    return offset + np.minimum(lowest - offset, 0.0)
