"""The self-collision report of a motion, frame by frame, from the robot's self-collision model
(``harmon.robots.self_collision``: URDF collision geometry, the pairs worth checking).

Collisions are reported by pair, with the body parts involved (``left_arm/torso``,
``left_hand/right_hand``, ...), the deepest penetration and the time ranges on the motion's clock.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.robots.model import RobotModel
from harmon.robots.self_collision import SelfCollisionModel, self_collision_model
from harmon.types import RobotMotion

MERGE_GAP_S = 0.1  # [s] collision runs closer than this merge into one time range


@dataclass(frozen=True)
class PairCollision:
    first: str  # link name
    second: str  # link name
    parts: str  # "partA/partB", sorted
    frames: int
    max_depth: float  # [m] deepest penetration
    ranges: tuple[tuple[float, float], ...]  # [s] (start, end) on the motion's clock

    def as_dict(self) -> dict:
        return {
            "links": [self.first, self.second],
            "parts": self.parts,
            "frames": self.frames,
            "max_depth_cm": round(100 * self.max_depth, 2),
            "time_ranges_s": [[round(a, 3), round(b, 3)] for a, b in self.ranges],
        }


@dataclass(frozen=True)
class CollisionReport:
    frames_checked: int
    frames_in_collision: int
    frames_flagged: np.ndarray  # (T,) bool
    pairs: tuple[PairCollision, ...]
    pairs_checked: int
    excluded: dict[str, int]

    def summary(self) -> dict:
        by_parts: dict[str, int] = {}
        for p in self.pairs:
            by_parts[p.parts] = by_parts.get(p.parts, 0) + p.frames
        return {
            "method": "pinocchio+coal, URDF collision geometry",
            "frames_checked": self.frames_checked,
            "frames_in_collision": self.frames_in_collision,
            "pairs_checked": self.pairs_checked,
            "pairs_excluded": self.excluded,
            "frames_by_parts": by_parts,
            "pairs": [p.as_dict() for p in self.pairs],
        }


def check_self_collisions(motion: RobotMotion, robot: RobotModel, *, stride: int = 1) -> CollisionReport:
    """Collisions of every ``stride``-th frame of ``motion`` on ``robot``'s self-collision model."""
    model = self_collision_model(robot)
    frames = np.arange(0, motion.num_frames, max(int(stride), 1))
    q = robot.to_q(motion.root_pos, motion.root_quat, robot.reorder(motion))
    hits = np.zeros((len(frames), len(model.pair_index)), bool)
    depths = np.zeros_like(hits, dtype=np.float64)
    for row, t in enumerate(frames):
        hits[row], depths[row] = model.collide(q[t], model.active)
    pairs = [
        _pair(model, k, frames[hits[:, k]], depths[:, k], motion.fps, stride) for k in np.flatnonzero(hits.any(axis=0))
    ]
    pairs.sort(key=lambda p: (-p.frames, p.parts))
    flagged = hits.any(axis=1)
    return CollisionReport(
        len(frames), int(flagged.sum()), np.asarray(flagged), tuple(pairs), len(model.active), dict(model.excluded)
    )


def _pair(
    model: SelfCollisionModel, k: int, frames: np.ndarray, depths: np.ndarray, fps: float, stride: int
) -> PairCollision:
    """The report of pair ``k``, in collision at ``frames`` (motion frame indices)."""
    a, b = model.pair_index[k]
    parts = "/".join(sorted((model.parts[a], model.parts[b])))
    ranges = _ranges(frames / fps, stride / fps)
    return PairCollision(model.links[a], model.links[b], parts, len(frames), float(depths.max()), ranges)


def _ranges(times: np.ndarray, step: float) -> tuple[tuple[float, float], ...]:
    out: list[list[float]] = []
    for t in times:
        if out and t - out[-1][1] <= step + MERGE_GAP_S:
            out[-1][1] = float(t)
        else:
            out.append([float(t), float(t)])
    return tuple((a, b) for a, b in out)
