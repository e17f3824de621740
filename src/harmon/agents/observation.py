"""What the judge and adjust agents look at, as numbers: the robot's keypoints at the sampled frames.

A language model sees rendered frames; the offline agents read the same frames' forward
kinematics instead. Positions are in the body frame of each frame: origin the pelvis projected
on the floor, x the pelvis heading, y the robot's left, z up (metres), as in the evaluation.

Body places: ``head`` (head frame), ``chest`` (in front of the torso frame, between the shoulders
and the waist), ``left_hip`` / ``right_hip`` (the thigh frames), besides the robot's keypoints.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.kinematics import MotionKinematics
from harmon.robots import RobotModel
from harmon.types import RobotMotion

SIDES: tuple[str, ...] = ("left", "right")
ACTIVE_DISTANCE = 0.05  # [m] a wrist farther than this from its frame-0 position is moving
ENGAGED_SHARE = 0.5  # a hand at least this share of its largest excursion away is doing the gesture
CHEST_FORWARD = 0.10  # [m] chest point ahead of the torso frame
CHEST_UP = 0.05  # [m] chest point above the torso frame


def sample_frames(num_frames: int, count: int = 4) -> np.ndarray:
    """(count,) equally spaced frame indices, first and last included (the rendered frames)."""
    count = max(int(count), 1)
    if count == 1:
        return np.zeros(1, dtype=int)
    return np.array([int(round(k * (num_frames - 1) / (count - 1))) for k in range(count)])


@dataclass(frozen=True)
class Observation:
    """Keypoints of one robot motion at its sampled frames (and wrist activity over all frames)."""

    sampled: np.ndarray  # (N,) frame indices
    fps: float  # [Hz]
    num_frames: int
    points: dict[str, np.ndarray]  # name -> (N, 3) [m] body frame at the sampled frames
    world: dict[str, np.ndarray]  # name -> (N, 3) [m] world frame at the sampled frames
    heading: np.ndarray  # (N,) [rad] pelvis yaw at the sampled frames
    deviation: dict[str, np.ndarray]  # side -> (T,) [m] hand distance from its frame-0 body position
    arm_reach: float  # [m] how far a hand gets from its shoulder keypoint (the spec's arms.reach)

    @property
    def count(self) -> int:
        return int(len(self.sampled))

    def hand(self, side: str) -> np.ndarray:
        """(N, 3) [m] body-frame hand positions."""
        return self.points[f"{side}_hand"]

    def active_window(self, side: str) -> tuple[int, int] | None:
        """First and last frame where the hand is away from its start, or None if it never leaves."""
        moving = np.flatnonzero(self.deviation[side] > ACTIVE_DISTANCE)
        if len(moving) == 0:
            return None
        return int(moving[0]), int(moving[-1])

    def engaged(self, side: str) -> np.ndarray:
        """(T,) bool: the hand is at least half its largest excursion (and 5 cm) away from its start."""
        deviation = self.deviation[side]
        return deviation > max(ACTIVE_DISTANCE, ENGAGED_SHARE * float(deviation.max()))

    def engaged_sampled(self, side: str) -> np.ndarray:
        """(N,) bool: the sampled frames where the hand is doing its gesture."""
        return self.engaged(side)[self.sampled]

    def summary(self) -> dict:
        """JSON-ready keypoints per sampled frame, in centimetres (for recordings and reports)."""
        return {
            "frames": self.sampled.tolist(),
            "points_cm": {k: np.round(100 * v, 1).tolist() for k, v in self.points.items()},
        }


def observe(
    motion: RobotMotion, robot: RobotModel, count: int = 4, kinematics: MotionKinematics | None = None
) -> Observation:
    """The keypoints of ``motion`` at ``count`` equally spaced frames (``kinematics``: its sweep, when
    the caller has it)."""
    kin = kinematics or MotionKinematics.of(motion, robot)
    names = [*kin.keypoints, "left_hip", "right_hip", "chest"]
    torso, torso_pos = kin.frame_rotation("torso"), kin.position("torso")  # (T, 3, 3), (T, 3)
    chest = torso_pos + CHEST_FORWARD * torso[:, :, 0] + CHEST_UP * torso[:, :, 2]
    hips = [kin.retarget_position("l_hip"), kin.retarget_position("r_hip")]
    pos = np.concatenate([kin.keypoint_pos, np.stack([*hips, chest], axis=1)], axis=1)  # (T, K + 3, 3)
    body = kin.to_body(pos)  # each frame's body frame
    sampled = sample_frames(motion.num_frames, count)
    deviation = {
        side: np.linalg.norm(body[:, names.index(f"{side}_hand")] - body[0, names.index(f"{side}_hand")], axis=1)
        for side in SIDES
    }
    return Observation(
        sampled=sampled,
        fps=motion.fps,
        num_frames=motion.num_frames,
        points={n: body[sampled, i] for i, n in enumerate(names)},
        world={n: pos[sampled, i] for i, n in enumerate(names)},
        heading=kin.pelvis_yaw[sampled],
        deviation=deviation,
        arm_reach=robot.spec.arms.reach,
    )
