"""A synthetic 22-joint human for importer tests: SMPL-like rest proportions, Y up, facing +Z."""

from __future__ import annotations

import numpy as np

from harmon.skeleton import JOINT_NAMES, PARENTS

# joint -> offset from its parent [m] in a Y-up frame, facing +Z, the body's left on +X
OFFSETS_YUP: dict[str, tuple[float, float, float]] = {
    "pelvis": (0.0, 0.93, 0.0),
    "l_hip": (0.07, -0.09, 0.0), "r_hip": (-0.07, -0.09, 0.0), "spine1": (0.0, 0.11, -0.02),
    "l_knee": (0.03, -0.38, 0.0), "r_knee": (-0.03, -0.38, 0.0), "spine2": (0.0, 0.135, 0.0),
    "l_ankle": (-0.01, -0.40, -0.04), "r_ankle": (0.01, -0.40, -0.04), "spine3": (0.0, 0.053, 0.02),
    "l_foot": (0.02, -0.055, 0.12), "r_foot": (-0.02, -0.055, 0.12), "neck": (0.0, 0.21, -0.04),
    "l_collar": (0.08, 0.12, -0.03), "r_collar": (-0.08, 0.12, -0.03), "head": (0.0, 0.065, 0.05),
    "l_shoulder": (0.09, 0.03, -0.01), "r_shoulder": (-0.09, 0.03, -0.01),
    "l_elbow": (0.26, 0.0, -0.02), "r_elbow": (-0.26, 0.0, -0.02),
    "l_wrist": (0.25, 0.0, 0.0), "r_wrist": (-0.25, 0.0, 0.0),
}  # fmt: skip


def rest_body_yup() -> np.ndarray:
    """(22, 3) [m] a T-pose, Y up, facing +Z, feet near y = 0."""
    out = np.zeros((len(JOINT_NAMES), 3))
    for j, name in enumerate(JOINT_NAMES):
        parent = PARENTS[j]
        out[j] = (out[parent] if parent >= 0 else 0.0) + np.array(OFFSETS_YUP[name])
    return out


def swaying_motion_yup(frames: int = 40, fps: float = 20.0) -> np.ndarray:
    """(T, 22, 3) [m] the rest body walking +Z at 1 m/s while its right wrist rises, Y up."""
    body = rest_body_yup()
    t = np.arange(frames) / fps
    joints = np.repeat(body[None], frames, axis=0)
    joints[:, :, 2] += t[:, None]  # forward along +Z
    joints[:, JOINT_NAMES.index("r_wrist"), 1] += 0.3 * t / t[-1]
    return joints
