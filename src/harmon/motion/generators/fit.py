"""Fitting a motion clip to a requested duration: trim it, or loop it with a crossfade.

A loop starts each repetition where the previous one is (pelvis position on the floor and heading
carried on), so walking keeps going forward and a turn keeps turning; the seam is a smooth-step
crossfade of joint positions over ``crossfade`` seconds.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from harmon.errors import InputError
from harmon.geometry import rot_z
from harmon.motion.canonical import facing_yaw
from harmon.skeleton import INDEX
from harmon.types import HumanMotion, SmplParams

CROSSFADE = 0.5  # [s] default seam length of a loop

_PELVIS = INDEX["pelvis"]
_FLOOR = np.array([1.0, 1.0, 0.0])  # keeps x and y of a point, drops its height


def _mean_yaw(joints: np.ndarray) -> float:
    """[rad] circular mean heading of a few frames (one frame's heading sways with the gait)."""
    yaw = facing_yaw(joints)
    return float(np.arctan2(np.sin(yaw).mean(), np.cos(yaw).mean()))


def loop_joints(joints: np.ndarray, frames: int, blend: int) -> tuple[np.ndarray, int]:
    """(frames, 22, 3) [m] ``joints`` (T, 22, 3) repeated with ``blend``-frame seams; and the number of seams."""
    count = len(joints)
    blend = int(np.clip(blend, 0, count // 3))
    out = joints.copy()
    seams = 0
    head = joints[: max(blend, 1)]
    while len(out) < frames:
        start = len(out) - blend
        tail = out[start : start + max(blend, 1)] if blend else out[-1:]
        turn = rot_z(_mean_yaw(tail) - _mean_yaw(head))
        anchor = out[start, _PELVIS] if blend else out[-1, _PELVIS]
        piece = (joints - joints[0, _PELVIS] * _FLOOR) @ turn.T + anchor * _FLOOR  # (T, 22, 3)
        if blend:
            w = np.linspace(0.0, 1.0, blend + 2)[1:-1]
            w = (w * w * (3.0 - 2.0 * w))[:, None, None]  # smooth step, 0 -> 1
            out[start:] = (1.0 - w) * out[start:] + w * piece[:blend]
            out = np.concatenate([out, piece[blend:]])
        else:
            out = np.concatenate([out, piece[1:]])
        seams += 1
    return out[:frames], seams


def fit_duration(
    motion: HumanMotion, duration: float | None, crossfade: float = CROSSFADE
) -> tuple[HumanMotion, dict[str, Any]]:
    """``motion`` trimmed or looped to ``duration`` [s] (None: unchanged), and a record of what was done."""
    info: dict[str, Any] = {"clip_frames": motion.num_frames, "clip_duration": round(motion.duration, 4)}
    if duration is None:
        return motion, {**info, "fit": "whole clip"}
    if not (np.isfinite(duration) and duration > 0):
        raise InputError("duration", f"must be a positive number of seconds, got {duration}")
    frames = int(round(duration * motion.fps)) + 1
    if frames <= motion.num_frames:
        smpl = motion.smpl
        if smpl is not None:
            smpl = SmplParams(poses=smpl.poses[:frames], trans=smpl.trans[:frames], betas=smpl.betas)
        fitted = replace(motion, joints=motion.joints[:frames].copy(), smpl=smpl)
        return fitted, {**info, "fit": "trimmed" if frames < motion.num_frames else "whole clip"}
    if motion.num_frames == 1:
        joints, seams = np.repeat(motion.joints, frames, axis=0), 0
    else:
        joints, seams = loop_joints(motion.joints, frames, int(round(crossfade * motion.fps)))
    fitted = replace(motion, joints=joints, smpl=None)  # looped poses have no SMPL parameters
    return fitted, {**info, "fit": "looped", "seams": seams, "crossfade_s": crossfade}
