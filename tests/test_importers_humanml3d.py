"""HumanML3D joint files: Y up to the canonical frame, frame rate, bad arrays."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError, MotionFormatError
from harmon.motion.canonical import facing_yaw
from harmon.motion.importers.humanml3d import load_humanml3d
from harmon.skeleton import INDEX
from tests.human_body import swaying_motion_yup


def test_y_up_motion_becomes_z_up_facing_x(tmp_path):
    path = tmp_path / "walk.npy"
    np.save(path, swaying_motion_yup(frames=41).astype(np.float32))
    motion = load_humanml3d(path)
    assert motion.fps == 20.0 and motion.num_frames == 41 and motion.source == str(path)
    joints = motion.joints
    assert joints[0, INDEX["head"], 2] == pytest.approx(1.5, abs=0.01)  # head joint 1.5 m up
    assert joints[-1, INDEX["pelvis"], 0] == pytest.approx(2.0, abs=1e-5)  # walked 2 m forward, +x
    assert abs(facing_yaw(joints[:1])[0]) < 1e-6
    assert joints[-1, INDEX["r_wrist"], 2] - joints[0, INDEX["r_wrist"], 2] == pytest.approx(0.3, abs=1e-5)
    assert joints[0, INDEX["r_wrist"], 1] < -0.5  # right arm on -y
    assert load_humanml3d(path, fps=30).fps == 30.0


def test_real_sample_stands_on_the_floor(shared_data):
    motion = load_humanml3d(shared_data / "humanml3d" / "012314_joints.npy")
    assert motion.num_frames == 170
    feet = motion.joints[:, [INDEX["l_foot"], INDEX["r_foot"], INDEX["l_ankle"], INDEX["r_ankle"]], 2]
    assert np.percentile(feet.min(axis=1), 2) == pytest.approx(0.0, abs=1e-9)
    assert 1.3 < np.median(motion.joints[:, INDEX["head"], 2]) < 1.7


def test_bad_arrays_are_rejected_with_the_file_named(tmp_path):
    cases = {
        "wrong_shape": (np.zeros((10, 21, 3)), r"shape \(T, 22, 3\), got \(10, 21, 3\)"),
        "nan": (np.where(np.arange(10 * 66).reshape(10, 22, 3) == 5, np.nan, 0.0), "1 NaN"),
        "empty": (np.zeros((0, 22, 3)), "got \\(0, 22, 3\\)"),
        "strings": (np.full((2, 22, 3), "a"), "must be numbers"),
    }
    for name, (array, message) in cases.items():
        path = tmp_path / f"{name}.npy"
        np.save(path, array)
        with pytest.raises(MotionFormatError, match=message) as info:
            load_humanml3d(path)
        assert str(path) in str(info.value)
    truncated = tmp_path / "truncated.npy"
    truncated.write_bytes((tmp_path / "nan.npy").read_bytes()[:300])
    with pytest.raises(MotionFormatError, match="truncated.npy: cannot be read"):
        load_humanml3d(truncated)
    with pytest.raises(InputError, match="no such motion file"):
        load_humanml3d(tmp_path / "absent.npy")
    np.save(tmp_path / "ok.npy", swaying_motion_yup())
    with pytest.raises(InputError, match="fps must be positive"):
        load_humanml3d(tmp_path / "ok.npy", fps=0)
