"""``harmon robot init`` on the Unitree G1 by path: the chest frame, the standing pose, the warnings."""

from __future__ import annotations

import json
import tomllib

import numpy as np
import pinocchio as pin
import pytest

from harmon.cli import main
from harmon.robots import load_robot
from harmon.robots.self_collision import self_collision_model
from tests.conftest import SHARED

G1 = SHARED / "robots" / "unitree_g1" / "g1_29dof_with_hand_rev_1_0.urdf"


@pytest.fixture(scope="module")
def g1_init(tmp_path_factory) -> tuple[object, list[str]]:
    """The G1 spec written by init and the stderr lines it printed."""
    if not G1.is_file():
        pytest.skip(f"the Unitree G1 URDF is not at {G1}")
    capture = pytest.MonkeyPatch()
    import io
    import sys

    err = io.StringIO()
    capture.setattr(sys, "stderr", err)
    out = tmp_path_factory.mktemp("g1init") / "spec.toml"
    try:
        assert main(["robot", "init", str(G1), "--out", str(out), "--name", "g1"]) == 0
    finally:
        capture.undo()
    return out, err.getvalue().strip().splitlines()


def test_the_chest_frame_is_between_the_shoulders_not_at_the_waist(g1_init):
    spec, _ = g1_init
    robot = load_robot(str(spec))
    assert robot.spec.retarget_frames["spine3"] == "chest_center"
    q = robot.to_q(np.zeros(3), np.array([1.0, 0, 0, 0]), robot.neutral_joint_pos())
    pos, _ = robot.frame_placements(q, ["chest_center", "left_shoulder_roll_link", "torso_link"])
    chest, shoulder, torso = pos[0]
    assert abs(chest[2] - shoulder[2]) < 0.01  # [m] at shoulder height
    assert abs(chest[1]) < 0.005  # on the midline
    assert chest[2] - torso[2] > 0.2  # the torso link's origin is at the waist


def test_the_standing_pose_is_collision_free_for_every_flagged_pair(g1_init):
    spec, lines = g1_init
    flagged = [line for line in lines if "collide in the standing pose" in line]
    assert len(flagged) >= 2  # both hands in their thighs with the arms hanging down
    pairs = [tuple(line.split("harmon: warning: ")[1].split(" collide")[0].split(" and ")) for line in flagged]
    assert any("hand" in a + b and "hip" in a + b for a, b in pairs)
    robot = load_robot(str(spec))
    assert robot.spec.stand_pose  # written as [retarget.stand_pose]
    model = self_collision_model(robot)
    q = robot.to_q(np.array([0.0, 0.0, 1.0]), np.array([1.0, 0, 0, 0]), robot.stand_joint_pos())
    pin.updateGeometryPlacements(robot.model, robot.model.createData(), model.geom, model.data, q)
    names = [tuple(sorted((model.links[a], model.links[b]))) for a, b in model.pair_index]
    for pair in pairs:
        ks = [k for k, n in enumerate(names) if n == tuple(sorted(pair))]
        assert ks, pair
        for k in ks:
            assert pin.computeDistance(model.geom, model.data, k).min_distance > 0.0, pair


def test_the_arms_hang_down_slightly_away_from_the_thighs(g1_init):
    spec, _ = g1_init
    robot = load_robot(str(spec))
    frames = ["left_shoulder_roll_link", "left_hand_palm_link", "right_shoulder_roll_link", "right_hand_palm_link"]
    q = robot.to_q(np.zeros(3), np.array([1.0, 0, 0, 0]), robot.stand_joint_pos())
    pos, _ = robot.frame_placements(q, frames)
    ls, lh, rs, rh = pos[0]
    assert lh[2] < ls[2] - 0.3 and rh[2] < rs[2] - 0.3  # hanging down [m]
    assert lh[1] > ls[1] and rh[1] < rs[1]  # out to the side of the shoulder, not in front of the belly
    assert abs(lh[0] - ls[0]) < 0.1  # not held forward


def test_large_fit_residuals_are_one_warning_line_each(g1_init):
    _, lines = g1_init
    residual = [line for line in lines if "the T-pose fit misses" in line]
    # the G1's knees and ankles sit 5.4 cm from a human layout; its shoulders no longer (chest frame)
    assert {line.split("(SMPL ")[1].split(")")[0] for line in residual} == {"l_knee", "r_knee", "l_ankle", "r_ankle"}
    assert all(line.startswith("harmon: warning: ") and "cm, over 5 cm" in line for line in residual)


def test_the_spec_round_trips_with_its_standing_pose(g1_init, tmp_path):
    spec, _ = g1_init
    text = spec.read_text()
    assert "[retarget.stand_pose]" in text and "# warning:" in text
    edited = tmp_path / "spec.toml"
    bent = tomllib.loads(text)["retarget"]["stand_pose"]["left_elbow_joint"]
    assert text.count(f"left_elbow_joint = {bent}\n") == 1
    edited.write_text(text.replace(f"left_elbow_joint = {bent}\n", "left_elbow_joint = 1.25\n"))
    raw = tomllib.loads(edited.read_text())
    robot = load_robot(str(edited))
    assert robot.spec.stand_pose == pytest.approx(raw["retarget"]["stand_pose"])
    assert robot.spec.stand_pose["left_elbow_joint"] == pytest.approx(1.25)
    assert main(["robot", "check", str(edited)]) == 0


def test_structural_neighbours_are_ignored_but_a_hand_on_a_thigh_is_not():
    if not G1.is_file():
        pytest.skip(f"the Unitree G1 URDF is not at {G1}")
    from harmon.robots.infer.contacts import structural
    from harmon.robots.infer.kinematics import Kinematics

    kin = Kinematics.load(G1)
    assert structural(kin, "torso_link", "left_shoulder_roll_link")  # two joints apart: built so
    assert structural(kin, "left_elbow_link", "left_wrist_pitch_link")
    assert not structural(kin, "left_hand_thumb_2_link", "left_hip_roll_link")  # a pose problem
    assert not structural(kin, "torso_link", "left_hand_palm_link")  # the hand is 8 joints below


def test_a_g1_motion_from_the_init_spec_starts_with_the_hands_off_the_thighs(g1_init, tmp_path):
    spec, _ = g1_init
    out = tmp_path / "wave"
    args = ["generate", "a person waves with the left hand", "--robot", str(spec), "--out", str(out)]
    assert main([*args, "--no-render"]) == 0
    robot = load_robot(str(spec))
    model = self_collision_model(robot)
    motion = np.load(out / "motion.npz", allow_pickle=True)
    q = robot.to_q(motion["root_pos"][0], motion["root_quat"][0], motion["joint_pos"][0])
    hit, _ = model.collide(q, model.active)
    assert not hit.any(), [model.links[k] for p in np.flatnonzero(hit) for k in model.pair_index[p]]
    report = json.loads((out / "report.json").read_text())
    assert report["quality"]["collision"]["share"] <= 0.05  # 0.12 with the hands starting in the thighs
