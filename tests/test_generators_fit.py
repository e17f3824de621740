"""Fitting clips to a duration: trimming, and looping that carries position and heading on."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError
from harmon.geometry import rot_z
from harmon.motion.canonical import canonicalize, facing_yaw, yup_to_zup
from harmon.motion.generators.fit import fit_duration
from harmon.skeleton import INDEX
from harmon.types import HumanMotion, SmplParams
from tests.human_body import rest_body_yup, swaying_motion_yup


def walking(frames=41):
    return HumanMotion(canonicalize(yup_to_zup(swaying_motion_yup(frames))), fps=20.0, source="walk")


def turning(frames=41, degrees=90.0):
    body = canonicalize(yup_to_zup(rest_body_yup()[None]))[0]
    yaw = np.radians(np.linspace(0, degrees, frames))
    return HumanMotion(np.stack([body @ rot_z(a).T for a in yaw]), fps=20.0, source="turn")


def test_trim_keeps_the_first_frames_and_smpl_parameters():
    motion = walking()
    smpl = SmplParams(poses=np.zeros((41, 72)), trans=np.zeros((41, 3)), betas=np.ones(10))
    fitted, info = fit_duration(HumanMotion(motion.joints, 20.0, smpl=smpl), 1.0)
    assert fitted.num_frames == 21 and fitted.duration == pytest.approx(1.0)
    assert np.array_equal(fitted.joints, motion.joints[:21])
    assert fitted.smpl.poses.shape == (21, 72) and info["fit"] == "trimmed"
    same, info = fit_duration(motion, None)
    assert same is motion and info["fit"] == "whole clip"


def test_loop_keeps_walking_forward_without_jumps():
    motion = walking()  # 2 s at 1 m/s along +x
    fitted, info = fit_duration(motion, 7.0)
    assert fitted.num_frames == 141 and info["fit"] == "looped" and info["seams"] >= 3
    pelvis = fitted.joints[:, INDEX["pelvis"]]
    steps = np.linalg.norm(np.diff(pelvis, axis=0), axis=1)
    assert steps.max() < 0.06  # [m/frame] never more than 1.2 m/s: no jump back at a seam
    assert pelvis[-1, 0] > 5.0 and abs(pelvis[-1, 1]) < 0.05  # kept going forward


def test_loop_carries_the_heading_on():
    fitted, _ = fit_duration(turning(), 6.0)  # a 90 degree turn in 2 s, looped to 6 s
    yaw = np.degrees(np.unwrap(facing_yaw(fitted.joints)))
    assert yaw[-1] > 200  # about three quarter turns, not back and forth
    assert np.all(np.diff(yaw) > -1e-6)  # always turning the same way


def test_single_frame_and_bad_durations():
    still = HumanMotion(walking().joints[:1], fps=20.0)
    fitted, _ = fit_duration(still, 1.0)
    assert fitted.num_frames == 21 and np.allclose(fitted.joints, still.joints[0])
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(InputError, match="duration"):
            fit_duration(still, bad)
