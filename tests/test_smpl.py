"""The SMPL skeleton: loading a model file, shape-dependent rest joints, posed joints by FK."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError, MotionFormatError
from harmon.motion.smpl import REST_TO_CANONICAL, SmplModel
from harmon.skeleton import INDEX
from tests.human_body import write_smpl_model


@pytest.fixture()
def model_and_rest(tmp_path):
    rest = write_smpl_model(tmp_path / "smpl.npz")
    return SmplModel.load(tmp_path / "smpl.npz"), rest


def test_rest_joints_are_linear_in_shape(model_and_rest):
    model, rest = model_and_rest
    assert model.num_joints == 24 and model.num_betas == 10
    assert model.parents[:4] == (-1, 0, 0, 0) and model.parents[23] == 21
    assert np.allclose(model.rest_joints(), rest)
    betas = np.random.default_rng(3).normal(size=10)
    j0, a = model.rest_joints_linear()
    assert j0.shape == (24, 3) and a.shape == (24, 3, 10)
    direct = model.j_regressor @ (model.v_template + model.shapedirs @ betas)
    assert np.allclose(model.rest_joints(betas), direct)
    assert np.allclose(j0 + a @ betas, direct)
    # more coefficients than the model has are cut, fewer are padded with zeros
    assert np.allclose(model.rest_joints(np.concatenate([betas, [5.0] * 6])), direct)
    assert np.allclose(model.rest_joints(betas[:3]), j0 + a[:, :, :3] @ betas[:3])


def test_rest_joints_in_harmon_axes_stand_up_facing_x(model_and_rest):
    model, _rest = model_and_rest
    j0, a = model.rest_joints_linear(canonical=True)
    body = j0 - j0[0]
    assert body[INDEX["head"], 2] > 0.5  # z up
    assert body[INDEX["l_hip"], 1] > 0.05 and body[INDEX["r_hip"], 1] < -0.05  # left on +y
    assert body[INDEX["l_foot"], 0] - body[INDEX["l_ankle"], 0] > 0.1  # toes forward, +x
    betas = np.linspace(-1, 1, 10)
    assert np.allclose(j0 + a @ betas, model.rest_joints(betas) @ REST_TO_CANONICAL.T)
    assert np.isclose(np.linalg.det(REST_TO_CANONICAL), 1.0)


def test_bending_the_right_elbow_90_degrees_moves_the_wrist(model_and_rest):
    model, rest = model_and_rest
    poses = np.zeros((2, 72))
    poses[1, 3 * INDEX["r_elbow"] + 2] = np.pi / 2  # +90 deg about the rest frame's z (Y up)
    trans = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]])
    joints = model.joints(poses, trans)
    assert joints.shape == (2, 24, 3)
    assert np.allclose(joints[0], rest)
    elbow, wrist = joints[1, INDEX["r_elbow"]], joints[1, INDEX["r_wrist"]]
    assert np.allclose(elbow, rest[INDEX["r_elbow"]] + [1, 2, 3])
    # the forearm pointed 25 cm along -x; turned +90 deg about z it points 25 cm down (-y)
    assert np.allclose((wrist - elbow) * 100, [0.0, -25.0, 0.0], atol=1e-9)
    assert np.allclose(joints[1, 23] - wrist, [0.0, -0.08, 0.0])  # the hand follows
    assert np.allclose(joints[1, INDEX["l_wrist"]], rest[INDEX["l_wrist"]] + [1, 2, 3])


def test_root_rotation_turns_the_body_about_the_pelvis(model_and_rest):
    model, rest = model_and_rest
    poses = np.zeros((1, 66))  # only the 22 body joints: the hands stay at rest
    poses[0, 0] = np.pi / 2  # +90 deg about x: the Y-up body stands along +z
    joints = model.joints(poses)[0]
    assert np.allclose(joints[0], rest[0])
    head_up = joints[INDEX["head"]] - joints[0]
    assert head_up[2] == pytest.approx(rest[INDEX["head"], 1] - rest[0, 1]) and abs(head_up[1]) < 0.1


def test_bad_model_files(tmp_path):
    write_smpl_model(tmp_path / "nokeys.npz", J_regressor=None)
    with pytest.raises(InputError, match="lacks keys \\['J_regressor'\\]"):
        SmplModel.load(tmp_path / "nokeys.npz")
    write_smpl_model(tmp_path / "shape.npz", J_regressor=np.zeros((24, 5)))
    with pytest.raises(InputError, match="J_regressor must be"):
        SmplModel.load(tmp_path / "shape.npz")
    order = np.array([[-1, *range(23)], list(range(24))])
    order[0, 5] = 9  # joint 5 before its parent 9
    write_smpl_model(tmp_path / "order.npz", kintree_table=order)
    with pytest.raises(InputError, match="after its parent"):
        SmplModel.load(tmp_path / "order.npz")
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(InputError, match="cannot be read"):
        SmplModel.load(tmp_path / "junk.npz")
    with pytest.raises(InputError, match="no such SMPL model file"):
        SmplModel.load(tmp_path / "absent.npz")
    write_smpl_model(tmp_path / "ok.npz")
    with pytest.raises(MotionFormatError, match="poses must be"):
        SmplModel.load(tmp_path / "ok.npz").joints(np.zeros((3, 70)))
