"""Resampling a motion for export: joints interpolated, the root rotation slerped, the clock kept."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from harmon.export.resample import frame_times, resample
from harmon.geometry import wxyz_to_xyzw
from tests.export_cases import assert_unit_and_continuous, flipped_signs, turning_wave


def test_the_same_rate_keeps_every_frame_exactly():
    motion = turning_wave(fps=50.0)
    clip = resample(motion, 50.0)
    assert clip.num_frames == motion.num_frames
    assert np.array_equal(clip.joint_pos, motion.joint_pos)
    assert np.array_equal(clip.root_pos, motion.root_pos)
    assert np.allclose(np.abs(np.sum(clip.root_quat * motion.root_quat, axis=1)), 1.0)


def test_new_frames_sit_on_the_new_clock_up_to_the_last_frame():
    times = frame_times(61, 30.0, 50.0)  # 2 s at 30 fps
    assert len(times) == 101
    assert times[-1] == 2.0
    assert np.allclose(np.diff(times), 0.02)
    assert len(frame_times(1, 30.0, 50.0)) == 1


def test_joints_and_root_position_are_linear_between_source_frames():
    motion = turning_wave(fps=30.0)
    clip = resample(motion, 50.0)
    t_src = np.arange(motion.num_frames) / motion.fps
    t_new = np.arange(clip.num_frames) / 50.0
    for j in (0, 17, motion.joint_pos.shape[1] - 1):
        assert np.abs(clip.joint_pos[:, j] - np.interp(t_new, t_src, motion.joint_pos[:, j])).max() < 1e-12
    assert np.abs(clip.root_pos[:, 0] - np.interp(t_new, t_src, motion.root_pos[:, 0])).max() < 1e-12


def test_root_rotation_is_slerped_like_scipy_even_from_sign_flipped_input():
    motion = turning_wave(fps=30.0)
    clip = resample(flipped_signs(motion), 50.0)
    t_src = np.arange(motion.num_frames) / motion.fps
    t_new = np.arange(clip.num_frames) / 50.0
    reference = Slerp(t_src, Rotation.from_quat(wxyz_to_xyzw(motion.root_quat)))(t_new)
    error = (Rotation.from_quat(wxyz_to_xyzw(clip.root_quat)) * reference.inv()).magnitude()
    assert np.rad2deg(error.max()) < 1e-6
    assert_unit_and_continuous(clip.root_quat)


def test_downsampling_keeps_the_start_and_the_duration():
    motion = turning_wave(fps=50.0, seconds=3.0)
    clip = resample(motion, 30.0)
    assert clip.num_frames == 91
    assert np.array_equal(clip.joint_pos[0], motion.joint_pos[0])
    assert abs(clip.duration - motion.duration) < 1e-9
