"""The files in DIR/execute/: each readable, consistent with the plan and with its documented frame."""

from __future__ import annotations

import json
import pickle

import numpy as np
import pytest

from harmon.execute.exporters import export_plan, read_locomotion, read_upper_body
from harmon.execute.locomotion import integrate_commands, path_error
from harmon.execute.plan import plan_execution
from harmon.geometry import xyzw_to_wxyz
from harmon.robots import load_robot
from tests.robot_motions import circle_walk, wave

ROBOT = load_robot("gr1t1")


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    out = tmp_path_factory.mktemp("execute")
    plan = plan_execution(circle_walk(seconds=4.0), ROBOT)
    return plan, export_plan(plan, ROBOT, out)


def test_locomotion_json_commands_integrate_back_to_the_pelvis_path(exported):
    plan, files = exported
    rate, commands, start, segments = read_locomotion(files["locomotion"])
    assert rate == 50.0 and commands.shape == (plan.timeline.num_ticks, 3)
    doc = json.loads(files["locomotion"].read_text())
    assert doc["columns"] == ["t", "vx", "vy", "yaw_rate"] and "walk" in {s.mode for s in segments}
    pos, yaw = path_error(integrate_commands(commands, rate, start), plan.locomotion.target)
    assert pos < 0.10 and yaw < 10.0  # from the file alone (rounded to 1e-6)


def test_upper_body_npz_and_csv_hold_the_same_targets(exported):
    plan, files = exported
    ub = read_upper_body(files["upper_body_npz"])
    assert ub.joint_names == plan.upper_body.joint_names and np.allclose(ub.targets, plan.upper_body.targets)
    header = files["upper_body_csv"].read_text().splitlines()[0].split(",")
    assert header[0] == "time" and tuple(header[1:]) == ub.joint_names
    table = np.loadtxt(files["upper_body_csv"], delimiter=",", skiprows=1)
    assert np.allclose(table[:, 0], np.arange(len(table)) / 50.0)
    assert np.allclose(table[:, 1:], ub.targets, atol=1e-7)


def test_gmr_pickle_layout_and_frames(exported):
    plan, files = exported
    with open(files["gmr_pickle"], "rb") as fh:
        data = pickle.load(fh)
    assert set(data) == {"fps", "root_pos", "root_rot", "dof_pos", "local_body_pos", "link_body_list"}
    n = plan.timeline.num_ticks
    assert data["fps"] == 50.0 and data["root_pos"].shape == (n, 3) and data["dof_pos"].shape == (n, 54)
    assert np.allclose(xyzw_to_wxyz(data["root_rot"]), plan.root_quat)  # scalar-last quaternions
    links = data["link_body_list"]
    assert data["local_body_pos"].shape == (n, len(links), 3) and "base_link" in links
    assert np.allclose(data["local_body_pos"][:, links.index("base_link")], 0.0)  # pelvis frame
    # a link's world position = root position + root rotation applied to its local position
    motion = plan.whole_body_motion()
    world, _ = ROBOT.motion_frames(motion, ["left_foot_roll_link"])
    k = n // 2
    w, x, y, z = plan.root_quat[k]
    rot = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    local = data["local_body_pos"][k, links.index("left_foot_roll_link")]
    assert np.allclose(plan.root_pos[k] + rot @ local, world[k, 0], atol=1e-6)


def test_motion_csv_rows_are_root_xyz_quat_xyzw_then_joints(exported):
    plan, files = exported
    rows = np.loadtxt(files["motion_csv"], delimiter=",")
    assert rows.shape == (plan.timeline.num_ticks, 3 + 4 + 54)
    assert np.allclose(rows[:, :3], plan.root_pos, atol=1e-7)
    assert np.allclose(xyzw_to_wxyz(rows[:, 3:7]), plan.root_quat, atol=1e-7)
    assert np.allclose(rows[:, 7:], plan.joints.targets, atol=1e-7)


def test_standing_motion_exports_zero_walking_commands(tmp_path):
    plan = plan_execution(wave(seconds=1.0), ROBOT)
    files = export_plan(plan, ROBOT, tmp_path)
    _, commands, _, segments = read_locomotion(files["locomotion"])
    assert np.all(commands == 0.0) and [s.mode for s in segments] == ["stand"]
