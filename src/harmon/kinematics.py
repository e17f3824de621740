"""One forward-kinematics pass over a robot motion, read by every stage that measures one.

``MotionKinematics.of(motion, robot)`` places every frame the robot's spec names (its keypoints and
its retargeting frames, each URDF frame once) at every frame of the motion. The quality metrics
(``harmon.quality``), the evaluation signals and output contract (``harmon.evaluate``) and what the
offline agents observe (``harmon.agents.observation``) all read it:

- ``position(keypoint)``, ``frame_rotation(keypoint)`` and ``rotation(keypoint)``, the last
  corrected by the robot's neutral pose (at zero joints with an identity root every frame's x axis
  is the robot's forward and z its up);
- ``retarget_position(joint)``: the robot frame of an SMPL joint (the spec's retargeting frames);
- ``q``: the Pinocchio configurations, for collision and centre-of-mass queries;
- ``sole_corners`` and ``sole_height``: the spec's sole rectangle in the world, and the lowest point
  of each foot's collision shapes (``harmon.robots.soles``);
- ``pelvis_yaw``, ``body_pos`` and ``to_body``: the body frame (origin the pelvis on the floor, x its
  heading, y the robot's left, z up);
- ``longest_flight``: both soles off the floor.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from harmon.geometry import matrix_heading, rot_z
from harmon.robots.model import RobotModel
from harmon.robots.soles import lowest_point
from harmon.types import RobotMotion

FEET = ("left_foot", "right_foot")  # keypoints of the soles, in the order of ``sole_height``


@dataclass(frozen=True)
class MotionKinematics:
    """World placements of a robot's named frames over a motion."""

    motion: RobotMotion
    robot: RobotModel
    q: np.ndarray  # (T, nq) Pinocchio configurations of the full model
    frames: tuple[str, ...]  # URDF frames, the order of ``frame_pos`` and ``frame_rot``
    frame_pos: np.ndarray  # (T, F, 3) [m] world positions
    frame_rot: np.ndarray  # (T, F, 3, 3) world rotations
    neutral: np.ndarray  # (F, 3, 3) the frames' world rotations at zero joints and an identity root
    keypoints: tuple[str, ...]  # the spec's keypoint names, the order of ``body_pos``

    @classmethod
    def of(cls, motion: RobotMotion, robot: RobotModel) -> MotionKinematics:
        spec = robot.spec
        frames = tuple(dict.fromkeys([*spec.keypoints.values(), *spec.retarget_frames.values()]))
        q = robot.to_q(motion.root_pos, motion.root_quat, robot.reorder(motion))
        pos, rot = robot.frame_placements(q, list(frames))
        return cls(motion, robot, q, frames, pos, rot, robot.neutral_rotations(frames), tuple(spec.keypoints))

    @cached_property
    def _columns(self) -> dict[str, int]:
        return {f: k for k, f in enumerate(self.frames)}

    def _column(self, keypoint: str) -> int:
        return self._columns[self.robot.spec.keypoints[keypoint]]

    @property
    def fps(self) -> float:
        return self.motion.fps

    @property
    def num_frames(self) -> int:
        return self.motion.num_frames

    # ---- keypoints ----------------------------------------------------------------------------
    def index(self, keypoint: str) -> int:
        """Column of ``keypoint`` in ``keypoints`` (and ``body_pos``)."""
        return self.keypoints.index(keypoint)

    def position(self, keypoint: str) -> np.ndarray:
        """(T, 3) [m] world position of a keypoint."""
        return self.frame_pos[:, self._column(keypoint)]

    def frame_rotation(self, keypoint: str) -> np.ndarray:
        """(T, 3, 3) world rotation of a keypoint's URDF frame."""
        return self.frame_rot[:, self._column(keypoint)]

    def rotation(self, keypoint: str) -> np.ndarray:
        """(T, 3, 3) world rotation of a keypoint relative to its neutral orientation (x forward, z up)."""
        k = self._column(keypoint)
        return self.frame_rot[:, k] @ self.neutral[k].T

    @cached_property
    def keypoint_pos(self) -> np.ndarray:
        """(T, K, 3) [m] world positions of the keypoints, in ``keypoints`` order."""
        return self.frame_pos[:, [self._column(k) for k in self.keypoints]]

    def retarget_position(self, joint: str) -> np.ndarray:
        """(T, 3) [m] world position of the robot frame of SMPL joint ``joint`` (``retarget.frames``)."""
        return self.frame_pos[:, self._columns[self.robot.spec.retarget_frames[joint]]]

    # ---- the body frame -----------------------------------------------------------------------
    @cached_property
    def pelvis_yaw(self) -> np.ndarray:
        """(T,) [rad] unwrapped heading of the pelvis."""
        return np.unwrap(matrix_heading(self.rotation("pelvis")))

    def to_body(self, points: np.ndarray) -> np.ndarray:
        """(T, N, 3) [m] world ``points`` (T, N, 3) in each frame's body frame."""
        origin = self.position("pelvis").copy()
        origin[:, 2] = 0.0
        return np.einsum("tij,tkj->tki", rot_z(-self.pelvis_yaw), points - origin[:, None])

    @cached_property
    def body_pos(self) -> np.ndarray:
        """(T, K, 3) [m] keypoints in the body frame: origin the pelvis on the floor, x its heading."""
        return self.to_body(self.keypoint_pos)

    # ---- the soles ----------------------------------------------------------------------------
    @cached_property
    def sole_corners(self) -> np.ndarray:
        """(T, 2, 4, 3) [m] world corners of the left and right sole rectangles of the spec."""
        local = self.robot.spec.sole.corners()  # (4, 3) in the foot frame
        return np.stack(
            [self.position(f)[:, None] + np.einsum("tij,kj->tki", self.frame_rotation(f), local) for f in FEET],
            axis=1,
        )

    @cached_property
    def sole_height(self) -> np.ndarray:
        """(T, 2) [m] height above the floor of the lowest point of the left and right foot."""
        spec = self.robot.spec
        return np.stack(
            [lowest_point(self.robot, spec.keypoints[f], self.position(f), self.frame_rotation(f)) for f in FEET],
            axis=1,
        )

    def longest_flight(self, ground: float) -> tuple[int, int] | None:
        """[start, stop) frames of the longest run with both soles higher than ``ground`` [m], or None."""
        airborne = np.concatenate([[0], (self.sole_height.min(axis=1) > ground).astype(np.int8), [0]])
        edges = np.flatnonzero(np.diff(airborne))
        runs = list(zip(edges[::2].tolist(), edges[1::2].tolist(), strict=True))
        return max(runs, key=lambda r: r[1] - r[0]) if runs else None


__all__ = ["FEET", "MotionKinematics"]
