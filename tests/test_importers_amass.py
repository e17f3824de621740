"""AMASS SMPL parameters: posed through a model file into the canonical frame, or a clear error."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import MissingDependencyError, MotionFormatError
from harmon.motion.importers.amass import load_amass
from harmon.skeleton import INDEX
from tests.human_body import write_amass, write_smpl_model


@pytest.fixture()
def model_path(tmp_path):
    write_smpl_model(tmp_path / "smpl.npz")
    return tmp_path / "smpl.npz"


@pytest.mark.parametrize("width", [156, 72, 66])
def test_sequence_stands_up_walks_forward_and_keeps_its_parameters(tmp_path, model_path, width):
    path = write_amass(tmp_path / "seq.npz", width=width)
    motion = load_amass(path, smpl_model=model_path)
    joints = motion.joints
    assert motion.fps == 60.0 and motion.num_frames == 31
    assert joints[0, INDEX["head"], 2] == pytest.approx(1.5, abs=0.02)  # upright, feet on the floor
    assert joints[-1, INDEX["pelvis"], 0] == pytest.approx(1.5, abs=1e-6)  # walked 1.5 m along +x
    assert abs(joints[-1, INDEX["pelvis"], 1]) < 1e-6
    arm = joints[:, INDEX["r_wrist"]] - joints[:, INDEX["r_shoulder"]]
    assert arm[0, 1] < -0.45 and arm[-1, 2] < -0.45  # right arm out to the side (-y), then down
    assert motion.smpl is not None and motion.smpl.poses.shape == (31, width)
    assert np.allclose(motion.smpl.trans[0], [0.3, 0.2, 0.1])  # kept as in the file


def test_y_up_parameters_are_turned_z_up(tmp_path, model_path):
    motion = load_amass(write_amass(tmp_path / "yup.npz", z_up=False), smpl_model=model_path)
    assert motion.joints[0, INDEX["head"], 2] == pytest.approx(1.5, abs=0.02)
    assert motion.joints[-1, INDEX["pelvis"], 0] == pytest.approx(1.5, abs=1e-6)


def test_missing_model_framerate_and_bad_arrays(tmp_path, model_path):
    path = write_amass(tmp_path / "seq.npz")
    with pytest.raises(MissingDependencyError, match="--smpl-model PATH"):
        load_amass(path)
    no_rate = write_amass(tmp_path / "norate.npz", mocap_framerate=None)
    with pytest.raises(MotionFormatError, match="no mocap_framerate"):
        load_amass(no_rate, smpl_model=model_path)
    assert load_amass(no_rate, smpl_model=model_path, fps=120).fps == 120.0
    cases = {
        "narrow": ({"poses": np.zeros((31, 60))}, "K >= 22"),
        "trans": ({"trans": np.zeros((30, 3))}, r"trans must be \(31, 3\)"),
        "nan": ({"trans": np.full((31, 3), np.nan)}, "trans holds 93 NaN"),
        "keys": ({"poses": None}, "lacks keys \\['poses'\\]"),
    }
    for name, (override, message) in cases.items():
        bad = write_amass(tmp_path / f"{name}.npz", **override)
        with pytest.raises(MotionFormatError, match=message):
            load_amass(bad, smpl_model=model_path)
    np.save(tmp_path / "array.npy", np.zeros(3))
    with pytest.raises(MotionFormatError, match="is a NumPy .npy array, not an AMASS .npz"):
        load_amass(tmp_path / "array.npy", smpl_model=model_path)
