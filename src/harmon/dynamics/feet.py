"""Where the feet go once the contact schedule is planned: planted soles and retimed swings.

Each contact run of a sole becomes one plant: the foot frame's mean horizontal position and mean
heading over the frames the motion itself had the sole down, level, at the height that puts its
lowest point on the floor. A swing between two plants keeps the motion's own timing and path,
lightly smoothed (``SMOOTHING_S``: a retargeted foot can jump centimetres in the frame it lands),
and bent so that it leaves and reaches the plants exactly: the offsets between the swing's ends
and the plants fade out over ``BEND_S``; over ``EASE_S`` at each end it starts and stops at rest.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d

from harmon.dynamics.contacts import runs
from harmon.geometry import axis_angle_to_matrix, matrix_heading, matrix_to_axis_angle, rot_z, smoothstep
from harmon.robots.model import RobotModel
from harmon.robots.soles import lowest_point

SMOOTHING_S = 0.04  # [s] Gaussian sigma on swing paths in the air: a retargeted touch-down's jolt spread out
SMOOTH_ABOVE = 0.03  # [m] ... fully once the foot is this far above where it stands
CLEARANCE = 0.01  # [m] a bend leaves a swinging sole at least this high (or as high as it was)
EASE_S = 0.1  # [s] a sole leaves and reaches its plant from rest over this much of its swing
BEND_S = 0.2  # [s] a swing's offset onto its plant fades out over this much of it

Plant = tuple[np.ndarray, np.ndarray]  # (3,) [m] position and (3, 3) level rotation of a planted foot frame


@dataclass(frozen=True)
class FootPaths:
    """World placements of the foot frames, per frame."""

    pos: np.ndarray  # (T, 2, 3) [m] left, right
    rot: np.ndarray  # (T, 2, 3, 3)


def level_height(robot: RobotModel, frame: str) -> float:
    """[m] height of the foot frame ``frame`` when its sole lies level on the floor."""
    return -float(lowest_point(robot, frame, np.zeros((1, 3)), np.eye(3)[None])[0])


def _plant(pos: np.ndarray, rot: np.ndarray, frames: np.ndarray, height: float) -> Plant:
    """(3,) position and (3, 3) level rotation of a plant: the mean over ``frames`` of ``pos`` (T, 3), ``rot``."""
    yaw = matrix_heading(rot[frames])
    heading = float(np.arctan2(np.sin(yaw).mean(), np.cos(yaw).mean()))
    return np.r_[pos[frames, :2].mean(axis=0), height], rot_z(heading)


def _fade(frames: int, fps: float) -> np.ndarray:
    """(frames,) weights from 1 (next to the plant before) to 0, over at most ``BEND_S``."""
    width = max(1.0, BEND_S * fps)
    steps = np.arange(1, frames + 1)
    return 1.0 - smoothstep(np.minimum(steps / min(width, frames + 1.0), 1.0))


def _bend(pos: np.ndarray, rot: np.ndarray, weight: np.ndarray, plant: tuple[np.ndarray, np.ndarray], at: int) -> None:
    """In place on a swing ``pos`` (F, 3), ``rot`` (F, 3, 3): moved by ``weight`` (F,) times the offset
    that takes the motion's foot at the swing's end ``at`` (its frame in ``pos``) onto ``plant``."""
    turn = matrix_to_axis_angle(plant[1] @ rot[at].T)  # world-frame rotation from the foot to the plant
    pos += weight[:, None] * (plant[0] - pos[at])
    rot[:] = axis_angle_to_matrix(weight[:, None] * turn) @ rot


def _ease(p: np.ndarray, frames: int, lift: bool) -> None:
    """In place on a swing ``p`` (F, 3) [m] with its plants at both ends: the horizontal path of its
    first (``lift``) or last ``frames`` steps replaced by a cubic from (to) rest at the plant that
    joins the swing with its own velocity, so a sole rises before it moves and lands without sliding
    (its height keeps the swing's own path)."""
    if frames < 2 or len(p) < 2 * frames + 2:
        return
    path = p if lift else p[::-1]
    start, joint = path[0].copy(), path[frames].copy()
    speed = path[frames + 1] - path[frames]  # [m per frame] the swing's own step where the cubic joins
    u = np.arange(1, frames)[:, None] / frames
    # Hermite: value start at 0 (at rest), value joint and slope ``speed * frames`` at 1
    cubic = start + (joint - start) * (3 * u * u - 2 * u**3) + speed * frames * (u**3 - u * u)
    path[1:frames, :2] = cubic[:, :2]


def _swing(
    pos: np.ndarray,
    rot: np.ndarray,
    sole: np.ndarray,
    span: tuple[int, int],
    ends: tuple[Plant | None, Plant | None],
    fps: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Placements over the swing frames ``span`` from the motion's (smoothed; its sole's lowest point
    ``sole`` (T,) [m] high), bent onto the plants ``ends`` (before, after; None where the motion
    begins or ends in the air)."""
    start, end = span
    lo, hi = max(start - 1, 0), min(end + 1, len(pos))  # the swing with its contact frames
    p = pos[lo:hi].copy()
    if hi - lo > 3:  # smoothed in the air only: near the floor the sole keeps its own path
        rise = smoothstep((p[:, 2] - min(p[0, 2], p[-1, 2])) / SMOOTH_ABOVE)[:, None]
        p = rise * gaussian_filter1d(p, SMOOTHING_S * fps, axis=0, mode="nearest") + (1.0 - rise) * p
    r = rot[lo:hi].copy()
    before, after = ends
    own_z = p[:, 2].copy()
    if before is not None:
        _bend(p, r, np.r_[1.0, _fade(len(p) - 1, fps)], before, 0)
    if after is not None:
        _bend(p, r, np.r_[1.0, _fade(len(p) - 1, fps)][::-1], after, len(p) - 1)
    drop = np.maximum(sole[lo:hi] - CLEARANCE, 0.0)  # [m] a bend may lower the swinging sole this much
    p[1:-1, 2] = np.maximum(p[1:-1, 2], (own_z - drop)[1:-1])
    ease = int(round(EASE_S * fps))
    if before is not None:
        _ease(p, ease, lift=True)
    if after is not None:
        _ease(p, ease, lift=False)
    first = start - lo
    return p[first : first + end - start], r[first : first + end - start]


def _one_foot(
    pos: np.ndarray,
    rot: np.ndarray,
    sole: np.ndarray,
    contact: np.ndarray,
    original: np.ndarray,
    height: float,
    fps: float,
) -> tuple[np.ndarray, np.ndarray]:
    out_p, out_r = pos.copy(), rot.copy()
    plants: dict[int, Plant] = {}  # run start -> plant
    ends: dict[int, Plant] = {}  # run end -> plant
    for start, end in runs(contact):
        own = np.flatnonzero(original[start:end]) + start
        plant = _plant(pos, rot, own if len(own) else np.arange(start, end), height)
        out_p[start:end], out_r[start:end] = plant
        plants[start], ends[end] = plant, plant
    for start, end in runs(~contact):
        before, after = ends.get(start), plants.get(end)
        if before is None and after is None:
            continue  # never on the floor: the motion's own path
        out_p[start:end], out_r[start:end] = _swing(pos, rot, sole, (start, end), (before, after), fps)
    return out_p, out_r


def foot_paths(
    robot: RobotModel,
    pos: np.ndarray,
    rot: np.ndarray,
    sole: np.ndarray,
    contact: np.ndarray,
    original: np.ndarray,
    fps: float,
) -> FootPaths:
    """The feet (T, 2, 3), (T, 2, 3, 3) (their soles' lowest points ``sole`` (T, 2) [m] high) planted
    over the schedule's ``contact`` (T, 2), with plants from the frames of ``original`` (T, 2)
    contact, and their swings bent onto the plants."""
    out_p, out_r = pos.copy(), rot.copy()
    for side, frame in enumerate(robot.spec.foot_frames):
        p, r = _one_foot(
            pos[:, side],
            rot[:, side],
            sole[:, side],
            contact[:, side],
            original[:, side],
            level_height(robot, frame),
            fps,
        )
        air = ~contact[:, side]  # a swing keeps CLEARANCE over the floor, or the height it had
        low = lowest_point(robot, frame, p[air], r[air])
        p[air, 2] += np.maximum(np.minimum(sole[air, side], CLEARANCE) - low, 0.0)
        out_p[:, side], out_r[:, side] = p, r
    return FootPaths(out_p, out_r)


__all__ = ["FootPaths", "foot_paths", "level_height"]
