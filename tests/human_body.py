"""Synthetic humans and motion files for importer tests: SMPL-like proportions, Y up, facing +Z."""

from __future__ import annotations

import numpy as np

from harmon.skeleton import INDEX, JOINT_NAMES, PARENTS

# joint -> offset from its parent [m] in a Y-up frame, facing +Z, the body's left on +X
OFFSETS_YUP: dict[str, tuple[float, float, float]] = {
    "pelvis": (0.0, 0.93, 0.0),
    "l_hip": (0.07, -0.09, 0.0),
    "r_hip": (-0.07, -0.09, 0.0),
    "spine1": (0.0, 0.11, -0.02),
    "l_knee": (0.03, -0.38, 0.0),
    "r_knee": (-0.03, -0.38, 0.0),
    "spine2": (0.0, 0.135, 0.0),
    "l_ankle": (-0.01, -0.40, -0.04),
    "r_ankle": (0.01, -0.40, -0.04),
    "spine3": (0.0, 0.053, 0.02),
    "l_foot": (0.02, -0.055, 0.12),
    "r_foot": (-0.02, -0.055, 0.12),
    "neck": (0.0, 0.21, -0.04),
    "l_collar": (0.08, 0.12, -0.03),
    "r_collar": (-0.08, 0.12, -0.03),
    "head": (0.0, 0.065, 0.05),
    "l_shoulder": (0.09, 0.03, -0.01),
    "r_shoulder": (-0.09, 0.03, -0.01),
    "l_elbow": (0.26, 0.0, -0.02),
    "r_elbow": (-0.26, 0.0, -0.02),
    "l_wrist": (0.25, 0.0, 0.0),
    "r_wrist": (-0.25, 0.0, 0.0),
}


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


SMPL_PARENTS = (*PARENTS, 20, 21)  # SMPL's 24 joints: the 22 above plus the two hands


def smpl_rest_joints() -> np.ndarray:
    """(24, 3) [m] the test body in SMPL's rest frame (Y up, pelvis near the origin)."""
    body = rest_body_yup() - np.array([0.0, 1.15, 0.0])
    hands = body[[JOINT_NAMES.index("l_wrist"), JOINT_NAMES.index("r_wrist")]] + [[0.08, 0, 0], [-0.08, 0, 0]]
    return np.concatenate([body, hands])


def write_smpl_model(path, num_betas: int = 10, seed: int = 0, **override) -> np.ndarray:
    """An SMPL-format model ``.npz``: three vertices per joint, J_regressor rows convex, so that the
    mean-shape rest joints are exactly :func:`smpl_rest_joints` (returned)."""
    rng = np.random.default_rng(seed)
    joints = smpl_rest_joints()
    num_joints = len(joints)
    vertices = np.zeros((3 * num_joints, 3))
    regressor = np.zeros((num_joints, 3 * num_joints))
    for j, centre in enumerate(joints):
        w = rng.uniform(0.2, 1.0, size=3)
        w /= w.sum()
        d1, d2 = rng.normal(scale=0.05, size=(2, 3))
        vertices[3 * j : 3 * j + 3] = [centre + d1, centre + d2, centre - (w[0] * d1 + w[1] * d2) / w[2]]
        regressor[j, 3 * j : 3 * j + 3] = w
    data = {
        "v_template": vertices,
        "shapedirs": rng.normal(scale=0.01, size=(len(vertices), 3, num_betas)),
        "J_regressor": regressor,
        "kintree_table": np.array([[4294967295, *SMPL_PARENTS[1:]], list(range(num_joints))], dtype=np.int64),
        "weights": np.eye(num_joints).repeat(3, axis=0),
        "f": np.arange(3 * num_joints).reshape(-1, 3),
    }
    data.update(override)
    np.savez(path, **{k: v for k, v in data.items() if v is not None})
    return joints


def write_results(path, **override):
    """Two samples of 60 padded frames: a standing body (30 frames) and a walk (41 frames)."""
    standing = np.repeat(rest_body_yup()[None], 60, axis=0)
    walking = np.concatenate([swaying_motion_yup(frames=41), np.zeros((19, 22, 3))])
    data = {
        "motion": np.stack([standing, walking]).transpose(0, 2, 3, 1).astype(np.float32),  # (N, 22, 3, T)
        "text": ["a person stands still", "a person walks forward and raises the right hand"],
        "lengths": np.array([30, 41]),
        "num_samples": 2,
        "num_repetitions": 1,
    }
    data.update(override)
    np.save(path, data)
    return path


def write_amass(path, frames=31, width=156, z_up=True, **override):
    """Walks 1.5 m along its facing direction while the right arm swings down by 90 deg."""
    poses = np.zeros((frames, width))
    if z_up:
        poses[:, 0] = np.pi / 2  # AMASS root orientation: rest frame (Y up) into the Z-up world
    poses[:, 3 * INDEX["r_shoulder"] + 2] = np.linspace(0, np.pi / 2, frames)
    forward = np.array([0.0, -1.0, 0.0]) if z_up else np.array([0.0, 0.0, 1.0])  # rest +Z, turned
    trans = np.linspace(0, 1.5, frames)[:, None] * forward + [0.3, 0.2, 0.1]
    data = {
        "poses": poses,
        "trans": trans,
        "betas": np.zeros(16),
        "mocap_framerate": np.array(60.0),
        "gender": "neutral",
    }
    data.update(override)
    np.savez(path, **{k: v for k, v in data.items() if v is not None})
    return path
