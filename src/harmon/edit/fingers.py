"""Finger intervals (the fingers role's degrees) to smooth per-frame finger joint angles.

Mapping onto the 12 actuated joints of the spec's ``fingers`` table:

- a bend of b degrees (0 straight ... 90 fully bent) sets the finger's proximal joint (the
  thumb: its pitch joint) to b / 90 of its URDF limit in the bending direction (the limit
  farther from zero: -91 deg for the GR1 fingers, +65.5 deg for the thumb pitch). So 90 is the
  fully bent finger the hand can make, and the evaluation's curl (joint / limit) equals b / 90.
- the thumb rotation "outward" leaves the thumb yaw joint at 0 (the thumb in the palm's
  plane, beside the index); "inward" turns it to its limit (-97 deg on the GR1), which forward
  kinematics shows swings the thumb tip in front of the palm, where it can fold across it.
- mimic joints (the intermediate and distal links) follow through ``RobotModel.apply_mimic``.

Interval k holds from sampled frame k to k+1. Poses change with minimum-jerk transitions
centred on the sampled frames between intervals, long enough to respect the joints' velocity
limits; the hands start open at frame 0 and ease into the first pose.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.agents.schemas import BEND_RANGE, FINGERS, SIDES, FingerInterval
from harmon.geometry import smoothstep
from harmon.robots import RobotModel

MIN_TRANSITION = 0.25  # [s] shortest change of hand pose
SPEED_MARGIN = 0.8  # use at most this share of a joint's velocity limit
PEAK = 1.875  # peak speed of a minimum-jerk move over its mean speed


@dataclass(frozen=True)
class FingerTrajectory:
    joint_names: tuple[str, ...]  # the 12 actuated finger joints
    values: np.ndarray  # (T, 12) [rad]


def finger_joints(robot: RobotModel) -> tuple[str, ...]:
    """Actuated finger joints: per side the thumb yaw, then the thumb and four fingers."""
    names = []
    for side in SIDES:
        table = robot.spec.fingers[side]
        names += [table["thumb_rot"], *(table[f] for f in FINGERS)]
    return tuple(names)


def bend_limit(robot: RobotModel, joint: str) -> float:
    """[rad] the URDF limit of ``joint`` farther from zero: its fully bent (or turned-in) angle."""
    j = robot.index(joint)
    lo, hi = float(robot.lower[j]), float(robot.upper[j])
    return hi if abs(hi) >= abs(lo) else lo


def pose_vector(entry: FingerInterval, robot: RobotModel) -> np.ndarray:
    """(12,) [rad] joint angles of one interval's answer, in ``finger_joints`` order."""
    out = []
    full = BEND_RANGE[1]
    for side in SIDES:
        table = robot.spec.fingers[side]
        inward = entry.thumb_rot(side) == "inward"
        out.append(bend_limit(robot, table["thumb_rot"]) if inward else 0.0)
        for f in FINGERS:
            out.append(entry.bend(side, f) / full * bend_limit(robot, table[f]))
    return np.array(out)


def finger_trajectory(
    intervals: list[FingerInterval],
    sampled: np.ndarray,
    num_frames: int,
    fps: float,
    robot: RobotModel,
) -> FingerTrajectory:
    """Per-frame finger joints for intervals between the sampled frames ``sampled`` (N,)."""
    names = finger_joints(robot)
    idx = robot.indices(names)
    speed = SPEED_MARGIN * robot.velocity[idx]  # (12,) [rad/s]
    poses = [np.zeros(len(names))] + [pose_vector(e, robot) for e in intervals]
    # transition i goes from poses[i] to poses[i + 1]; the first starts at frame 0
    times = np.arange(num_frames) / fps
    centres = [None] + [float(sampled[min(i, len(sampled) - 1)]) / fps for i in range(1, len(intervals))]
    values = np.tile(poses[0], (num_frames, 1))
    for i in range(len(intervals)):
        delta = poses[i + 1] - poses[i]
        if not np.any(np.abs(delta) > 1e-9):
            continue
        duration = max(MIN_TRANSITION, float(np.max(PEAK * np.abs(delta) / speed)))
        centre = duration / 2.0 if centres[i] is None else centres[i]
        start = max(0.0, centre - duration / 2.0)
        values = values + delta[None] * smoothstep((times - start) / duration)[:, None]
    step = robot.velocity[idx] / fps * 0.95  # (12,) [rad/frame] a safety net where moves overlap
    for t in range(1, num_frames):
        values[t] = values[t - 1] + np.clip(values[t] - values[t - 1], -step, step)
    values = np.clip(values, robot.lower[idx], robot.upper[idx])
    return FingerTrajectory(joint_names=names, values=values)
