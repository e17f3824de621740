"""MDM results.npy: choose a sample, trim it to its length, keep its prompt."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError, MotionFormatError
from harmon.motion.importers.mdm import load_mdm
from harmon.skeleton import INDEX
from tests.human_body import write_results


def test_sample_is_trimmed_and_carries_its_prompt(tmp_path):
    path = write_results(tmp_path / "results.npy")
    motion = load_mdm(path, sample=1)
    assert motion.num_frames == 41 and motion.fps == 20.0
    assert motion.text == "a person walks forward and raises the right hand"
    assert motion.joints[-1, INDEX["pelvis"], 0] == pytest.approx(2.0, abs=1e-5)  # walked +x
    assert motion.joints[-1, INDEX["r_wrist"], 2] - motion.joints[0, INDEX["r_wrist"], 2] == pytest.approx(
        0.3, abs=1e-5
    )
    still = load_mdm(path, sample=0)
    assert still.num_frames == 30 and still.text == "a person stands still"
    assert np.ptp(still.joints[:, INDEX["head"], 2]) < 1e-6


def test_real_motion_through_mdm_format(shared_data, tmp_path):
    joints = np.load(shared_data / "humanml3d" / "012314_joints.npy")  # (170, 22, 3)
    padded = np.concatenate([joints, np.zeros((26, 22, 3), np.float32)])[None].transpose(0, 2, 3, 1)
    path = write_results(tmp_path / "real.npy", motion=padded, text=["sample"], lengths=np.array([170]))
    from harmon.motion.importers.humanml3d import load_humanml3d

    assert np.allclose(load_mdm(path).joints, load_humanml3d(shared_data / "humanml3d" / "012314_joints.npy").joints)


def test_bad_results_files(tmp_path):
    cases = {
        "no_lengths": ({"lengths": None}, "lack keys \\['lengths'\\]"),
        "shape": ({"motion": np.zeros((2, 21, 3, 60))}, r"shape \(N, 22, 3, T\)"),
        "counts": ({"text": ["only one"]}, "2 motions but 1 texts"),
        "too_long": ({"lengths": np.array([30, 99])}, "length 99, outside 1..60"),
    }
    for name, (override, message) in cases.items():
        path = tmp_path / f"{name}.npy"
        if override.get("lengths", 0) is None:
            np.save(path, {"motion": np.zeros((1, 22, 3, 5)), "text": ["x"]})
        else:
            write_results(path, **override)
        with pytest.raises(MotionFormatError, match=message):
            load_mdm(path, sample=1 if name == "too_long" else 0)
    path = write_results(tmp_path / "ok.npy")
    with pytest.raises(InputError, match="sample must be in 0..1, got 2"):
        load_mdm(path, sample=2)
    np.save(tmp_path / "list.npy", np.array([{"motion": 1}, {"motion": 2}], dtype=object))
    with pytest.raises(MotionFormatError, match="not an MDM results file"):
        load_mdm(tmp_path / "list.npy")
    nan = np.full((1, 22, 3, 5), np.nan)
    write_results(tmp_path / "nan.npy", motion=nan, text=["x"], lengths=np.array([5]))
    with pytest.raises(MotionFormatError, match="NaN"):
        load_mdm(tmp_path / "nan.npy")
