"""Measurements of a human motion in a user's terms, shared by the composer tests."""

from __future__ import annotations

import numpy as np

from harmon.motion.generators.composer import ComposerGenerator
from harmon.skeleton import INDEX, PARENTS

_GEN = ComposerGenerator()


def motion(text: str, duration: float | None = None, seed: int = 0):
    """(joints (T, 22, 3) [m], plan dict) of a description."""
    out = _GEN.generate(text, duration=duration, seed=seed)
    return out.human.joints, out.plan


def heading(j: np.ndarray) -> np.ndarray:
    """(T,) [deg] unwrapped facing direction, + to the left."""
    across = (j[:, INDEX["l_hip"]] - j[:, INDEX["r_hip"]]) + (j[:, INDEX["l_shoulder"]] - j[:, INDEX["r_shoulder"]])
    return np.degrees(np.unwrap(np.arctan2(-across[:, 0], across[:, 1])))


def body(j: np.ndarray, joint: str) -> np.ndarray:
    """(T, 3) [m] a joint in the body frame: origin the pelvis on the floor, x its heading, y its left."""
    yaw = np.radians(heading(j))
    rel = j[:, INDEX[joint]] - j[:, INDEX["pelvis"]] * np.array([1.0, 1.0, 0.0])
    c, s = np.cos(-yaw), np.sin(-yaw)
    return np.stack([c * rel[:, 0] - s * rel[:, 1], s * rel[:, 0] + c * rel[:, 1], rel[:, 2]], axis=1)


def travel(j: np.ndarray) -> np.ndarray:
    """(T, 2) [m] pelvis displacement in the initial heading frame (x forward, y left)."""
    return j[:, INDEX["pelvis"], :2] - j[0, INDEX["pelvis"], :2]


def torso_pitch(j: np.ndarray) -> np.ndarray:
    """(T,) [deg] forward lean of pelvis -> neck from vertical."""
    up = j[:, INDEX["neck"]] - j[:, INDEX["pelvis"]]
    yaw = np.radians(heading(j))
    forward = up[:, 0] * np.cos(yaw) + up[:, 1] * np.sin(yaw)
    return np.degrees(np.arctan2(forward, up[:, 2]))


def head_pitch(j: np.ndarray) -> np.ndarray:
    """(T,) [deg] neck -> head bone tilted forward relative to the spine3 -> neck bone (+ looks down)."""
    chest = j[:, INDEX["neck"]] - j[:, INDEX["spine3"]]
    head = j[:, INDEX["head"]] - j[:, INDEX["neck"]]
    yaw = np.radians(heading(j))
    f = np.stack([np.cos(yaw), np.sin(yaw)], axis=1)

    def angle(v: np.ndarray) -> np.ndarray:
        return np.degrees(np.arctan2(np.sum(v[:, :2] * f, axis=1), v[:, 2]))

    return angle(head) - angle(chest) - (angle(head[:1]) - angle(chest[:1]))


def bone_lengths(j: np.ndarray) -> np.ndarray:
    """(T, 21) [m] length of every bone."""
    child = np.arange(1, len(PARENTS))
    return np.linalg.norm(j[:, child] - j[:, np.array(PARENTS[1:])], axis=-1)


def episodes(mask: np.ndarray) -> int:
    """How many separate runs of True."""
    m = np.asarray(mask, dtype=int)
    return int(np.sum(np.diff(np.concatenate([[0], m])) == 1))


def reversals(signal: np.ndarray, amplitude: float) -> int:
    """Direction reversals of ``signal`` where every swing between extremes is at least ``amplitude``."""
    count, direction, extreme = 0, 0, float(signal[0])
    for v in map(float, signal[1:]):
        if direction == 0:
            if abs(v - signal[0]) >= amplitude:
                direction, extreme = (1 if v > signal[0] else -1), v
        elif direction * (v - extreme) > 0:
            extreme = v
        elif abs(v - extreme) >= amplitude:
            count, direction, extreme = count + 1, -direction, v
    return count


def planted_slide(j: np.ndarray, fps: float = 30.0) -> float:
    """[m/s] fastest horizontal ankle speed over frames where that foot rests flat on the floor."""
    worst = 0.0
    for ankle, toe in ((INDEX["l_ankle"], INDEX["l_foot"]), (INDEX["r_ankle"], INDEX["r_foot"])):
        flat = (np.abs(j[:, ankle, 2] - j[0, ankle, 2]) < 1e-4) & (j[:, toe, 2] < 1e-3)
        both = flat[1:] & flat[:-1]
        speed = np.linalg.norm(np.diff(j[:, ankle, :2], axis=0), axis=1) * fps
        if both.any():
            worst = max(worst, float(speed[both].max()))
    return worst
