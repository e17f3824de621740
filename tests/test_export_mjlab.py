"""``--format mjlab``: mjlab's tracking NPZ, bodies in MuJoCo's model order, and a dataset's packed layout."""

from __future__ import annotations

import json

import numpy as np
import pytest

from harmon.export.kinematics import kinematic_model
from harmon.export.mjlab import MOTION_FIELDS
from tests.export_cases import (
    POS_TOL,
    assert_bodies_match,
    assert_unit_and_continuous,
    batch_output,
    export,
    fd,
    motion_folder,
    turning_wave,
)
from tests.test_export_kinematics import _default_mujoco_bodies

KEYS = {*MOTION_FIELDS, "fps", "joint_names", "body_names"}


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    root = tmp_path_factory.mktemp("mjlab")
    motion = turning_wave(fps=30.0)
    result = export(motion_folder(root / "wave", motion), root / "out", "mjlab")
    with np.load(root / "out" / "wave.npz") as data:
        arrays = {k: data[k] for k in data.files}
    return motion, result, arrays


def test_one_npz_with_mjlabs_keys_at_50_fps(exported):
    _, result, data = exported
    assert set(data) == KEYS
    assert data["fps"].tolist() == [50.0]
    t, j = data["joint_pos"].shape
    b = len(data["body_names"])
    assert t == 101 and j == len(data["joint_names"])
    assert data["body_pos_w"].shape == (t, b, 3) and data["body_quat_w"].shape == (t, b, 4)
    assert data["body_lin_vel_w"].shape == data["body_ang_vel_w"].shape == (t, b, 3)
    assert all(data[k].dtype == np.float32 for k in MOTION_FIELDS)
    assert result.clips[0].files == ("wave.npz",)


def test_bodies_and_joints_are_in_mujocos_model_order(exported, robot):
    _, _, data = exported
    assert tuple(data["body_names"]) == _default_mujoco_bodies(robot.urdf_text, robot.spec.root_frame)
    assert tuple(data["joint_names"]) == kinematic_model(robot).joint_names


def test_joint_angles_round_trip_and_rebuild_every_body_pose(exported, robot):
    motion, _, data = exported
    names = tuple(data["joint_names"])
    t_new = np.arange(len(data["joint_pos"])) / 50.0
    t_src = np.arange(motion.num_frames) / motion.fps
    for k in range(0, len(names), 7):
        source = np.interp(t_new, t_src, motion.column(names[k]))
        assert np.abs(data["joint_pos"][:, k] - source).max() <= POS_TOL
    pos, quat = data["body_pos_w"].astype(np.float64), data["body_quat_w"].astype(np.float64)
    assert_bodies_match(robot, pos[:, 0], quat[:, 0], data["joint_pos"], names, data["body_names"], pos, quat)
    assert_unit_and_continuous(quat)


def test_velocities_are_finite_differences(exported):
    _, _, data = exported
    assert np.abs(data["joint_vel"] - fd(data["joint_pos"], 50.0)).max() < 1e-3  # float32 rounding
    gap = np.linalg.norm(data["body_lin_vel_w"] - fd(data["body_pos_w"], 50.0), axis=-1)
    assert np.percentile(gap[1:-1], 99) < 0.02  # [m/s]
    assert np.abs(data["body_ang_vel_w"][:, 0, 2]).max() > 1.0  # the turn is there


def test_a_dataset_is_also_packed_like_mjlabs_packing_script(tmp_path):
    motions = {"walk/a": turning_wave(fps=50.0, seconds=1.0), "b": turning_wave(fps=30.0, seconds=1.5)}
    result = export(batch_output(tmp_path / "batch", motions, failed=("c",)), tmp_path / "out", "mjlab")
    packed = tmp_path / "out" / "packed"
    names = json.loads((packed / "motion_names.json").read_text())
    assert names == ["walk__a", "b"]
    ends = np.load(packed / "motion_ends.npy")
    assert ends.tolist() == [51, 51 + 76]
    assert np.load(packed / "fps.npy").tolist() == [50.0]
    for key in MOTION_FIELDS:
        parts = [np.load(tmp_path / "out" / f"{n}.npz")[key] for n in names]
        assert np.array_equal(np.load(packed / f"{key}.npy"), np.concatenate(parts))
    assert json.loads((packed / "joint_names.json").read_text()) == list(
        np.load(tmp_path / "out" / "b.npz")["joint_names"]
    )
    manifest = json.loads((tmp_path / "out" / "manifest.json").read_text())
    assert [c["name"] for c in manifest["clips"]] == names
    assert manifest["skipped"][0]["input"] == "/data/c.bvh"
    assert result.dataset and len(result.clips) == 2


def test_mjlabs_own_loader_reads_the_first_and_last_frames(exported):
    torch = pytest.importorskip("torch")
    commands = pytest.importorskip(
        "mjlab.tasks.tracking.mdp.commands", reason="mjlab is not installed (pip install mjlab)"
    )
    _, result, data = exported
    bodies = torch.arange(len(data["body_names"]))
    loader = commands.MotionLoader(str(result.out / "wave.npz"), bodies, device="cpu")
    assert loader.time_step_total == len(data["joint_pos"])
    for frame in (0, -1):
        assert np.allclose(loader.joint_pos[frame].numpy(), data["joint_pos"][frame])
        assert np.allclose(loader.body_pos_w[frame].numpy(), data["body_pos_w"][frame])
        assert np.allclose(loader.body_quat_w[frame].numpy(), data["body_quat_w"][frame])
        assert np.allclose(loader.body_ang_vel_w[frame].numpy(), data["body_ang_vel_w"][frame])
