"""The 22-joint SMPL / HumanML3D skeleton: names, parents, groups."""

from __future__ import annotations

JOINT_NAMES: tuple[str, ...] = (
    "pelvis",
    "l_hip",
    "r_hip",
    "spine1",
    "l_knee",
    "r_knee",
    "spine2",
    "l_ankle",
    "r_ankle",
    "spine3",
    "l_foot",
    "r_foot",
    "neck",
    "l_collar",
    "r_collar",
    "head",
    "l_shoulder",
    "r_shoulder",
    "l_elbow",
    "r_elbow",
    "l_wrist",
    "r_wrist",
)
NUM_JOINTS = len(JOINT_NAMES)
PARENTS: tuple[int, ...] = (-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19)
INDEX: dict[str, int] = {name: i for i, name in enumerate(JOINT_NAMES)}

FOOT_JOINTS: tuple[int, ...] = (INDEX["l_ankle"], INDEX["r_ankle"], INDEX["l_foot"], INDEX["r_foot"])
LEFT_FOOT: tuple[int, int] = (INDEX["l_ankle"], INDEX["l_foot"])
RIGHT_FOOT: tuple[int, int] = (INDEX["r_ankle"], INDEX["r_foot"])


def children(joint: int) -> list[int]:
    """Indices of the joints whose parent is ``joint``."""
    return [i for i, p in enumerate(PARENTS) if p == joint]
