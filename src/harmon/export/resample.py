"""A robot motion on another clock: positions and joints interpolated linearly, the root rotation by slerp.

The new frames sit at ``t_k = k / fps`` from the first frame up to the last frame's time (included
when it falls on the new clock), so a clip keeps its start, its duration to within one new frame,
and every original frame when the rates are equal. The root quaternions are made continuous first
(no sign flip between frames), so slerp always takes the short way and the output stays continuous.
"""

from __future__ import annotations

import numpy as np

from harmon.geometry import quat_continuous, quat_slerp
from harmon.types import RobotMotion

SAME_RATE = 1e-9  # [Hz] rates closer than this are equal: the motion is kept frame for frame


def frame_times(num_frames: int, fps: float, new_fps: float) -> np.ndarray:
    """(N,) [s] times of the frames on the new clock, within the motion's ``(num_frames - 1) / fps``."""
    duration = (num_frames - 1) / fps
    count = int(np.floor(duration * new_fps + 1e-6)) + 1
    return np.arange(count) / new_fps


def blend_weights(times: np.ndarray, num_frames: int, fps: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For each time (N,): the frame before it, the frame after it and the weight of the one after."""
    position = np.clip(times * fps, 0.0, num_frames - 1)
    before = np.minimum(np.floor(position).astype(int), max(num_frames - 2, 0))
    after = np.minimum(before + 1, num_frames - 1)
    return before, after, position - before


def resample(motion: RobotMotion, fps: float) -> RobotMotion:
    """``motion`` at ``fps`` [Hz], with continuous root quaternions (see the module docstring)."""
    quat = quat_continuous(motion.root_quat)
    if abs(fps - motion.fps) < SAME_RATE:
        return RobotMotion(
            motion.robot, motion.fps, motion.joint_names, motion.joint_pos, motion.root_pos, quat,
            text=motion.text, source=motion.source,
        )  # fmt: skip
    i0, i1, w = blend_weights(frame_times(motion.num_frames, motion.fps, fps), motion.num_frames, motion.fps)
    lin = w[:, None]
    return RobotMotion(
        motion.robot,
        fps,
        motion.joint_names,
        (1.0 - lin) * motion.joint_pos[i0] + lin * motion.joint_pos[i1],
        (1.0 - lin) * motion.root_pos[i0] + lin * motion.root_pos[i1],
        quat_continuous(quat_slerp(quat[i0], quat[i1], w)),
        text=motion.text,
        source=motion.source,
    )


__all__ = ["blend_weights", "frame_times", "resample"]
