"""Finger intervals (the fingers role's degrees) to smooth per-frame finger joint angles.

The agents speak of five fingers per hand by role (thumb, index, middle, ring, pinky) and a thumb
rotation; the robot spec's ``hands`` table says which of them the robot has and which joints move
each (``harmon.robots.spec.Hand``):

- a bend of b degrees (0 straight ... 90 fully bent) sets every joint of that finger to b / 90 of
  its curl range in its closing direction (``FingerJoint.angle``). On the GR1 that is the proximal
  joint (the thumb: its pitch joint) from 0 to its URDF limit farther from zero (-91 deg for the
  fingers, +65.5 deg for the thumb pitch), so 90 is the fully bent finger the hand can make and the
  evaluation's curl equals b / 90.
- the thumb rotation "outward" sets the spec's ``thumb_rotation.outward`` angle (the thumb beside
  the index), "inward" its ``inward`` angle (on the GR1 the yaw limit, -97 deg, which forward
  kinematics shows swings the thumb tip in front of the palm, where it can fold across it).
- a finger the robot does not have (the G1's Dex3 hands have no ring or pinky) is skipped, and
  :func:`missing_fingers` names it for the report.
- mimic joints (intermediate and distal links on the Fourier hands) follow through
  ``RobotModel.apply_mimic``.

Interval k holds from sampled frame k to k+1. Poses change with minimum-jerk transitions
centred on the sampled frames between intervals, long enough to respect the joints' velocity
limits; the hands start open at frame 0 and ease into the first pose.
"""

from __future__ import annotations

from collections.abc import Callable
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
    joint_names: tuple[str, ...]  # the actuated finger joints (``finger_joints``)
    values: np.ndarray  # (T, F) [rad]


def finger_joints(robot: RobotModel) -> tuple[str, ...]:
    """Actuated finger joints: per side the thumb rotation (if any), then each finger's joints."""
    names: list[str] = []
    for side in SIDES:
        hand = robot.spec.hands.get(side)
        if hand is not None:
            names += hand.joints()
    return tuple(names)


def missing_fingers(robot: RobotModel) -> tuple[str, ...]:
    """``side_finger`` names the agents may bend that this robot's hands do not have."""
    return tuple(f"{side}_{f}" for side in SIDES for f in FINGERS if not robot.spec.finger(side, f))


def _angles(robot: RobotModel, bend: Callable[[str, str], float], rotation: Callable[[str], str]) -> np.ndarray:
    """(F,) [rad] in ``finger_joints`` order for bends [deg] and thumb rotations by side and finger."""
    out: list[float] = []
    for side in SIDES:
        hand = robot.spec.hands.get(side)
        if hand is None:
            continue
        turn = hand.thumb_rotation
        if turn is not None:
            out.append(turn.inward if rotation(side) == "inward" else turn.outward)
        for f in FINGERS:
            out += [joint.angle(bend(side, f) / BEND_RANGE[1]) for joint in hand.fingers.get(f, ())]
    return np.array(out)


def pose_vector(entry: FingerInterval, robot: RobotModel) -> np.ndarray:
    """(F,) [rad] joint angles of one interval's answer, in ``finger_joints`` order."""
    return _angles(robot, entry.bend, entry.thumb_rot)


def open_pose(robot: RobotModel) -> np.ndarray:
    """(F,) [rad] the open hands: every finger straight, thumbs turned outward."""
    return _angles(robot, lambda side, finger: 0.0, lambda side: "outward")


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
    speed = SPEED_MARGIN * robot.velocity[idx]  # (F,) [rad/s]
    poses = [open_pose(robot)] + [pose_vector(e, robot) for e in intervals]
    # transition i goes from poses[i] to poses[i + 1]; the first starts at frame 0
    times = np.arange(num_frames) / fps
    centres: list[float | None] = [None] + [
        float(sampled[min(i, len(sampled) - 1)]) / fps for i in range(1, len(intervals))
    ]
    values = np.tile(poses[0], (num_frames, 1))
    for i in range(len(intervals)):
        delta = poses[i + 1] - poses[i]
        if not np.any(np.abs(delta) > 1e-9):
            continue
        duration = max(MIN_TRANSITION, float(np.max(PEAK * np.abs(delta) / speed)))
        given = centres[i]
        centre = duration / 2.0 if given is None else given
        start = max(0.0, centre - duration / 2.0)
        values = values + delta[None] * smoothstep((times - start) / duration)[:, None]
    step = robot.velocity[idx] / fps * 0.95  # (F,) [rad/frame] a safety net where moves overlap
    for t in range(1, num_frames):
        values[t] = values[t - 1] + np.clip(values[t] - values[t - 1], -step, step)
    values = np.clip(values, robot.lower[idx], robot.upper[idx])
    return FingerTrajectory(joint_names=names, values=values)
