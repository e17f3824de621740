"""Robot-proportioned synthetic humans for the editing tests: standing, one arm swinging up and back."""

from __future__ import annotations

import numpy as np

from harmon.retarget.robot_keypoints import t_pose_keypoints
from harmon.skeleton import INDEX
from harmon.types import HumanMotion

UPPER, LOWER = 0.25, 0.24  # [m] upper arm and forearm of the synthetic human


def _ease(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def standing_pose(robot) -> np.ndarray:
    """(22, 3) [m] a robot-proportioned human standing with the arms down, feet on z = 0."""
    kp = t_pose_keypoints(robot)
    base = np.zeros((22, 3))
    for name, pos in kp.items():
        base[INDEX[name]] = pos
    for s in ("l", "r"):
        sh = kp[f"{s}_shoulder"]
        base[INDEX[f"{s}_elbow"]] = sh + [0, 0, -UPPER]
        base[INDEX[f"{s}_wrist"]] = sh + [0, 0, -UPPER - LOWER]
        base[INDEX[f"{s}_collar"]] = (sh + kp["spine3"]) / 2
        base[INDEX[f"{s}_foot"]] = kp[f"{s}_ankle"] + [0.12, 0, -0.04]
    base[INDEX["spine1"]] = kp["spine3"] * 0.33
    base[INDEX["spine2"]] = kp["spine3"] * 0.66
    base[INDEX["neck"]] = (kp["spine3"] + kp["head"]) / 2
    base[:, 2] -= base[:, 2].min()
    return base


def arm_raise_human(
    robot,
    side: str = "r",
    peak_deg: float = 90.0,
    frames: int = 90,
    fps: float = 30.0,
    forward: bool = False,
    text: str = "",
) -> HumanMotion:
    """Standing with arms down; the ``side`` arm rises to ``peak_deg`` (0 down, 90 level, 180 up)
    sideways (or forward) over the first third, holds for the middle third and comes back down."""
    joints = np.repeat(standing_pose(robot)[None], frames, axis=0)
    u = np.arange(frames) / max(frames - 1, 1)
    angle = np.radians(peak_deg) * (_ease(3 * u) - _ease(3 * u - 2))  # (T,) up, hold, down
    out = 1.0 if side == "l" else -1.0
    direction = np.stack(
        [
            np.sin(angle) if forward else np.zeros(frames),
            np.zeros(frames) if forward else out * np.sin(angle),
            -np.cos(angle),
        ],
        axis=1,
    )
    sh = joints[:, INDEX[f"{side}_shoulder"]]
    joints[:, INDEX[f"{side}_elbow"]] = sh + UPPER * direction
    joints[:, INDEX[f"{side}_wrist"]] = sh + (UPPER + LOWER) * direction
    return HumanMotion(joints, fps=fps, text=text, source="synthetic arm raise")


def standing_human(robot, frames: int = 60, fps: float = 30.0) -> HumanMotion:
    return arm_raise_human(robot, peak_deg=0.0, frames=frames, fps=fps)
