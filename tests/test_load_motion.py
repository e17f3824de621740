"""load_motion: format detection by extension and content, explicit formats, bad names and files."""

from __future__ import annotations

import re

import numpy as np
import pytest

from harmon.errors import InputError, MissingDependencyError, MotionFormatError, UnknownNameError
from harmon.motion import FORMATS, detect_format, load_motion
from tests.human_body import swaying_motion_yup, write_amass, write_results, write_smpl_model


@pytest.fixture()
def files(tmp_path, shared_data):
    hml = shared_data / "humanml3d"
    write_smpl_model(tmp_path / "smpl.npz")
    return {
        "bvh": shared_data / "bandai" / "dataset-1_bow_normal_001.bvh",
        "humanml3d": hml / "012314_joints.npy",
        "hml263": hml / "012314_vecs.npy",
        "mdm": write_results(tmp_path / "results.npy"),
        "amass": write_amass(tmp_path / "seq.npz"),
        "model": tmp_path / "smpl.npz",
    }


def test_auto_detects_every_format(files):
    for name in FORMATS:
        assert detect_format(files[name])[0] == name
        model = {"smpl_model": files["model"]} if name == "amass" else {}
        motion = load_motion(files[name], **model)
        assert motion.joints.shape[1:] == (22, 3) and motion.num_frames > 10, name
        assert load_motion(files[name], format=name, **model).num_frames == motion.num_frames
    assert load_motion(files["mdm"], sample=1).text.startswith("a person walks")
    assert load_motion(files["humanml3d"], fps=25).fps == 25.0
    assert load_motion(files["bvh"], bvh_map="bandai").fps == 30.0


def test_joints_and_features_of_one_motion_agree(files):
    a, b = load_motion(files["humanml3d"]), load_motion(files["hml263"])
    assert np.max(np.abs(a.joints - b.joints)) < 1e-4


def test_names_and_files_that_cannot_work(files, tmp_path):
    with pytest.raises(UnknownNameError, match="unknown motion format 'fbx'; valid: amass, auto, bvh"):
        load_motion(files["bvh"], format="fbx")
    with pytest.raises(InputError, match="no such motion file"):
        load_motion(tmp_path / "nothing.bvh")
    with pytest.raises(MissingDependencyError, match="--smpl-model"):
        load_motion(files["amass"])
    (tmp_path / "motion.fbx").write_text("x")
    with pytest.raises(MotionFormatError, match="unknown motion file extension '.fbx'"):
        load_motion(tmp_path / "motion.fbx")
    np.save(tmp_path / "odd.npy", np.zeros((10, 24, 3)))
    with pytest.raises(MotionFormatError, match=r"array of shape \(10, 24, 3\)"):
        load_motion(tmp_path / "odd.npy")
    np.savez(tmp_path / "other.npz", a=np.zeros(3))
    with pytest.raises(MotionFormatError, match="needs SMPL 'poses'"):
        load_motion(tmp_path / "other.npz")
    np.save(tmp_path / "walk.npy", swaying_motion_yup())
    with pytest.raises(MotionFormatError, match="is a NumPy .npy array, not a BVH file"):
        load_motion(tmp_path / "walk.npy", format="bvh")
    with pytest.raises(MotionFormatError, match="holds pickled objects"):
        load_motion(files["mdm"], format="humanml3d")


@pytest.mark.parametrize(
    ("name", "options", "refused"),
    [
        ("bvh", {"sample": 3}, "--sample: does not apply to bvh input (only to mdm)"),
        ("bvh", {"smpl_model": "smpl.npz"}, "--smpl-model: does not apply to bvh input (only to amass)"),
        ("humanml3d", {"bvh_map": "bandai"}, "--bvh-map: does not apply to humanml3d input (only to bvh)"),
        ("mdm", {"fps": 0.01}, "--fps: must be between 1 and 1000 Hz"),
    ],
)
def test_options_the_format_does_not_use_are_refused(files, name, options, refused):
    with pytest.raises(InputError, match=re.escape(refused)):
        load_motion(files[name], **options)


def test_a_wrong_explicit_format_names_what_the_file_is(files):
    with pytest.raises(MotionFormatError, match="is a BVH motion-capture text file, not a NumPy .npy array"):
        load_motion(files["bvh"], format="mdm")
    with pytest.raises(MotionFormatError, match="is a BVH motion-capture text file, not an AMASS .npz"):
        load_motion(files["bvh"], format="amass")
    with pytest.raises(MotionFormatError, match="is a zip archive \\(.npz\\), not a BVH file"):
        load_motion(files["amass"], format="bvh")
