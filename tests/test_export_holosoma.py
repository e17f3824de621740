"""``--format holosoma``: holosoma's tracking NPZ, full qpos and qvel, every link named, the world first."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.export.kinematics import kinematic_model
from harmon.geometry import quat_rotate
from tests.export_cases import (
    POS_TOL,
    assert_bodies_match,
    assert_unit_and_continuous,
    export,
    fd,
    motion_folder,
    turning_wave,
)

KEYS = {"fps", "joint_pos", "joint_vel", "body_pos_w", "body_quat_w", "body_lin_vel_w", "body_ang_vel_w"}


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    root = tmp_path_factory.mktemp("holosoma")
    motion = turning_wave(fps=50.0)
    result = export(motion_folder(root / "wave", motion), root / "out", "holosoma")
    with np.load(root / "out" / "wave.npz") as data:
        arrays = {k: data[k] for k in data.files}
    return motion, result, arrays


def test_keys_shapes_and_names_as_holosomas_loader_checks_them(exported, robot):
    _, _, data = exported
    assert set(data) == {*KEYS, "joint_names", "body_names"}
    joints, bodies = list(data["joint_names"]), list(data["body_names"])
    t = len(data["joint_pos"])
    assert data["fps"].tolist() == [50] and data["fps"].dtype == np.int64
    assert data["joint_pos"].shape == (t, len(joints) + 7) and data["joint_vel"].shape == (t, len(joints) + 6)
    assert data["body_pos_w"].shape == (t, len(bodies), 3)
    assert bodies[0] == "world" and bodies[1:] == list(kinematic_model(robot, merge_fixed=False).body_names)
    assert set(robot.joint_names) == set(joints)
    assert np.array_equal(data["body_quat_w"][:, 0], np.tile([1.0, 0, 0, 0], (t, 1)))


def test_qpos_round_trips_the_motion_and_rebuilds_every_link(exported, robot):
    motion, _, data = exported
    qpos, names = data["joint_pos"], list(data["joint_names"])
    assert np.abs(qpos[:, :3] - motion.root_pos).max() <= POS_TOL
    assert np.abs(qpos[:, 7:] - motion.joint_pos[:, [motion.joint_index(n) for n in names]]).max() <= POS_TOL
    assert np.allclose(np.abs(np.sum(qpos[:, 3:7] * motion.root_quat, axis=1)), 1.0)  # wxyz
    links = list(data["body_names"][1:])
    pos, quat = data["body_pos_w"][:, 1:], data["body_quat_w"][:, 1:]
    assert_bodies_match(robot, qpos[:, :3], qpos[:, 3:7], qpos[:, 7:], names, links, pos, quat)
    assert_unit_and_continuous(data["body_quat_w"])


def test_qvel_follows_mujocos_convention_and_finite_differences(exported):
    _, _, data = exported
    qpos, qvel = data["joint_pos"], data["joint_vel"]
    assert np.abs(qvel[:, 6:] - fd(qpos[:, 7:], 50.0)).max() < 1e-9
    assert np.abs(qvel[:, :3] - fd(qpos[:, :3], 50.0)).max() < 1e-9
    # the free joint's angular velocity is in the root frame; the root body's is in the world frame
    root = list(data["body_names"]).index("base_link")
    world = quat_rotate(qpos[:, 3:7], qvel[:, 3:6])
    assert np.abs(world - data["body_ang_vel_w"][:, root]).max() < 1e-9
    assert np.abs(data["body_ang_vel_w"][:, root, 2]).max() > 1.0


def test_holosomas_own_loader_reads_the_first_and_last_frames(exported, robot):
    pytest.importorskip("torch")
    wbt = pytest.importorskip(
        "holosoma.managers.command.terms.wbt", reason="holosoma is not installed (pip install holosoma)"
    )
    _, result, data = exported
    bodies, joints = list(data["body_names"][1:]), list(data["joint_names"])
    loader = wbt.MotionLoader(str(result.out / "wave.npz"), bodies, joints, device="cpu")
    assert loader.time_step_total == len(data["joint_pos"])
    for frame in (0, -1):
        assert np.allclose(loader.joint_pos[frame].numpy(), data["joint_pos"][frame, 7:], atol=1e-6)
        assert np.allclose(loader.body_pos_w[frame].numpy(), data["body_pos_w"][frame, 1:], atol=1e-6)
        xyzw = loader.body_quat_w[frame].numpy()  # holosoma keeps quaternions scalar last
        assert np.allclose(xyzw[:, [3, 0, 1, 2]], data["body_quat_w"][frame, 1:], atol=1e-6)
