"""Turn the channels into joint positions: feet, pelvis (kept within leg reach), trunk, arms, FK."""

from __future__ import annotations

import numpy as np

from harmon.geometry import rot_z, rpy_to_matrix
from harmon.motion.generators.composer.body import (
    SPINE_SHARE,
    PoseArrays,
    apply,
    forward_kinematics,
)
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.timing import gaussian_smooth, slerp
from harmon.skeleton import INDEX

REACH = 0.985  # stance legs stay below this fraction of their length
HANG_UPPER = np.array([0.12, 0.1, -1.0])  # world-frame hanging directions (left arm; y mirrored)
HANG_LOWER = np.array([0.25, 0.03, -1.0])


def compose(buf: PoseBuffer) -> np.ndarray:
    """(T, 22, 3) [m] joints in the canonical frame (pelvis over the origin facing +x at frame 0)."""
    body = buf.body
    foot_offsets = [body.offsets[INDEX["l_foot"]], body.offsets[INDEX["r_foot"]]]
    rendered = [plan.render(buf.t, foot_offsets[k]) for k, plan in enumerate(buf.feet)]
    ankle = np.stack([r[0] for r in rendered])  # (2, T, 3)
    foot_yaw = np.stack([r[1] for r in rendered])
    foot_pitch = np.stack([r[2] for r in rendered])
    contact = np.stack([r[3] for r in rendered])

    heading = rot_z(buf.root_yaw)  # (T, 3, 3)
    shift = np.concatenate([buf.pelvis_shift, np.zeros((buf.n, 1))], axis=1)
    pelvis = np.concatenate([buf.root_xy, np.zeros((buf.n, 1))], axis=1) + apply(heading, shift)
    pelvis[:, 2] = body.pelvis_height + buf.pelvis_dz
    pelvis_rot = heading @ rpy_to_matrix(buf.pelvis_ang)
    pelvis[:, 2] -= _reach_drop(body, pelvis, pelvis_rot, ankle, contact)

    chest = pelvis_rot.copy()
    for share in SPINE_SHARE:
        chest = chest @ rpy_to_matrix(buf.spine * share)
    upper, lower = buf.arm_upper.copy(), buf.arm_lower.copy()
    for side in (0, 1):
        if np.any(buf.arm_hang[side] > 0):
            sign = 1.0 if side == 0 else -1.0
            hang_u = np.einsum("tji,j->ti", chest, HANG_UPPER * [1, sign, 1])
            hang_f = np.einsum("tji,j->ti", chest, HANG_LOWER * [1, sign, 1])
            upper[side] = slerp(upper[side], hang_u, np.clip(buf.arm_hang[side], 0, 1))
            lower[side] = slerp(lower[side], hang_f, np.clip(buf.arm_hang[side], 0, 1))
    pose = PoseArrays(
        pelvis=pelvis,
        pelvis_rot=pelvis_rot,
        spine=buf.spine,
        neck=_no_yaw(buf.neck),
        collar=buf.collar,
        arm_upper=upper,
        arm_lower=lower,
        ankle=ankle,
        foot_yaw=foot_yaw,
        foot_pitch=foot_pitch,
    )
    joints = forward_kinematics(body, pose)
    return _canonical(joints)


def _no_yaw(neck: np.ndarray) -> np.ndarray:
    """The head joint is a point: turning the head about the vertical would only move it sideways,
    which reads as a tilt; head yaw stays in the plan's head cues for the editing stage."""
    out = neck.copy()
    out[:, 2] = 0.0
    return out


def _reach_drop(body, pelvis: np.ndarray, pelvis_rot: np.ndarray, ankle: np.ndarray, contact: np.ndarray) -> np.ndarray:
    """(T,) [m] how far the pelvis must come down so every planted foot stays within reach."""
    drop = np.zeros(pelvis.shape[0])
    reach = REACH * body.leg
    for side, name in enumerate(("l_hip", "r_hip")):
        hip = pelvis + apply(pelvis_rot, body.offsets[INDEX[name]])
        d = hip - ankle[side]
        horizontal = np.minimum(np.linalg.norm(d[:, :2], axis=1), 0.95 * reach)
        allowed = np.sqrt(reach**2 - horizontal**2)
        need = np.where(contact[side], d[:, 2] - allowed, 0.0)
        drop = np.maximum(drop, need)
    radius = 4
    padded = np.pad(drop, radius, mode="edge")
    wide = np.max(np.stack([padded[k : k + len(drop)] for k in range(2 * radius + 1)]), axis=0)
    return np.maximum(gaussian_smooth(wide, 2.0), drop)


def _canonical(joints: np.ndarray) -> np.ndarray:
    """Pelvis over x = y = 0 and facing +x at frame 0 (a rotation about z and a shift)."""
    across = (joints[0, INDEX["l_hip"]] - joints[0, INDEX["r_hip"]]) + (
        joints[0, INDEX["l_shoulder"]] - joints[0, INDEX["r_shoulder"]]
    )
    yaw = np.arctan2(-across[0], across[1])  # left axis (0, 1) means facing +x
    rot = rot_z(np.array([-yaw]))[0]
    out = joints @ rot.T
    out[:, :, :2] -= out[0, INDEX["pelvis"], :2]
    return out
