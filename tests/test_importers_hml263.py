"""HumanML3D 263-dim features: joint recovery from the RIC part reproduces the dataset's joints."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import MotionFormatError
from harmon.motion.canonical import canonicalize, yup_to_zup
from harmon.motion.importers.hml263 import load_hml263, recover_from_ric
from harmon.skeleton import INDEX


def test_recovery_reproduces_the_dataset_joints(shared_data):
    features = np.load(shared_data / "humanml3d" / "012314_vecs.npy")
    expected = np.load(shared_data / "humanml3d" / "012314_joints.npy")
    recovered = recover_from_ric(features)  # HumanML3D's own frame, before canonicalisation
    assert recovered.shape == (170, 22, 3)
    assert np.max(np.abs(recovered - expected)) < 1e-4  # [m]
    motion = load_hml263(shared_data / "humanml3d" / "012314_vecs.npy")
    assert np.max(np.abs(motion.joints - canonicalize(yup_to_zup(expected)))) < 1e-4


def test_yaw_velocity_turns_the_body_and_root_velocity_moves_it():
    features = np.zeros((21, 263))
    features[:, 3] = 0.9  # root height [m]
    hip = 4 + 3 * (INDEX["l_hip"] - 1)
    features[:, hip : hip + 2] = [0.1, 0.85]  # left hip 10 cm to the root's +X (its left), 85 cm up
    features[:, 2] = 0.05  # 5 cm/frame forward (heading-frame +Z)
    features[:10, 0] = np.pi / 40  # turn 2 * 10 * pi/40 = 90 degrees over the first 10 frames
    joints = recover_from_ric(features)  # Y up
    assert np.allclose(joints[:, 0, 1], 0.9)
    first = joints[1, 0] - joints[0, 0]
    assert np.linalg.norm(first) == pytest.approx(0.05) and first[2] > 0.049  # forward is +Z at first
    hip = joints[:, INDEX["l_hip"]] - joints[:, 0]
    assert np.allclose(hip[0], [0.1, -0.05, 0.0])  # heights in the RIC part are absolute
    assert np.allclose(hip[-1], [0.0, -0.05, 0.1], atol=1e-9)  # left now points +Z: turned 90 deg
    step = joints[-1, 0] - joints[-2, 0]
    assert np.allclose(step, [-0.05, 0.0, 0.0], atol=1e-9)  # walking the new forward, -X


def test_second_sample_and_normalised_features(shared_data):
    folder = shared_data / "humanml3d"
    features = np.load(folder / "000612_vecs.npy")
    mean, std = np.load(folder / "Mean.npy"), np.load(folder / "Std.npy")
    plain = load_hml263(folder / "000612_vecs.npy")
    normalised = load_hml263("normalised", mean=mean, std=std, array=(features - mean) / std)
    assert plain.num_frames == 199
    assert np.max(np.abs(plain.joints - normalised.joints)) < 1e-4


def test_wrong_feature_shape_and_nan(tmp_path):
    np.save(tmp_path / "short.npy", np.zeros((5, 251)))
    with pytest.raises(MotionFormatError, match=r"short.npy: HumanML3D features must have shape \(T, 263\)"):
        load_hml263(tmp_path / "short.npy")
    bad = np.zeros((5, 263))
    bad[2, 7] = np.inf
    np.save(tmp_path / "inf.npy", bad)
    with pytest.raises(MotionFormatError, match="inf.npy: features holds 1 NaN or infinite"):
        load_hml263(tmp_path / "inf.npy")
