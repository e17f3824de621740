"""``--format sonic``: SONIC's reference-motion folders for the G1, joints in IsaacLab (breadth-first) order."""

from __future__ import annotations

import json

import numpy as np
import pytest

from harmon.errors import FormatRobotError, InputError
from harmon.export.kinematics import kinematic_model
from harmon.export.sonic import ISAACLAB_BODIES, ISAACLAB_JOINTS, TRACKED_BODIES
from harmon.geometry import yaw_quat
from harmon.robots import load_robot
from tests.export_cases import POS_TOL, assert_bodies_match, assert_unit_and_continuous, export, fd, motion_folder

FILES = ("joint_pos.csv", "joint_vel.csv", "body_pos.csv", "body_quat.csv", "body_lin_vel.csv", "body_ang_vel.csv")


def g1_motion(robot, fps: float = 30.0, seconds: float = 2.0):
    """A G1 turning on the spot, squatting a little and swinging its arms."""
    t = np.arange(int(seconds * fps) + 1) / fps
    q = np.zeros((len(t), len(robot.joint_names)))
    for side, sign in (("left", 1.0), ("right", -1.0)):
        q[:, robot.index(f"{side}_hip_pitch_joint")] = -0.3 - 0.2 * np.sin(np.pi * t)
        q[:, robot.index(f"{side}_knee_joint")] = 0.6 + 0.4 * np.sin(np.pi * t)
        q[:, robot.index(f"{side}_shoulder_pitch_joint")] = 0.8 * sign * np.sin(2 * np.pi * t)
    root = np.column_stack([0.1 * t, np.zeros_like(t), 0.75 - 0.05 * np.sin(np.pi * t)])
    return robot.make_motion(fps, q, root, yaw_quat(2.5 * t))


def _breadth_first(parents: tuple[int, ...]) -> list[int]:
    order, queue = [], [b for b, p in enumerate(parents) if p < 0]
    while queue:
        body = queue.pop(0)
        order.append(body)
        queue.extend(c for c, p in enumerate(parents) if p == body)
    return order


def test_isaaclab_order_is_the_breadth_first_order_of_the_g1(g1_body_spec):
    model = kinematic_model(load_robot(str(g1_body_spec)))
    bodies = [model.body_names[b] for b in _breadth_first(model.body_parents)]
    assert tuple(bodies) == ISAACLAB_BODIES  # the depth-first model order is another one
    assert model.body_names != ISAACLAB_BODIES
    moved_by = dict(zip(model.joint_body, model.joint_names, strict=True))
    assert tuple(moved_by[b] for b in ISAACLAB_BODIES[1:]) == ISAACLAB_JOINTS


@pytest.fixture(scope="module")
def exported(tmp_path_factory, g1_spec):
    robot = load_robot(str(g1_spec))  # the G1 with hands: its finger joints are left out
    root = tmp_path_factory.mktemp("sonic")
    motion = g1_motion(robot)
    result = export(motion_folder(root / "turn", motion), root / "out", "sonic", robot=robot)
    return robot, motion, result, root / "out" / "turn"


def test_one_folder_per_clip_with_sonics_files_and_metadata(exported):
    robot, _, result, folder = exported
    assert sorted(p.name for p in folder.iterdir()) == sorted([*FILES, "metadata.txt"])
    meta = (folder / "metadata.txt").read_text()
    assert "Body part indexes:\n[0 4 10 18 5 11 19 9 16 22 28 17 23 29]\n" in meta
    assert "Total timesteps: 101" in meta
    header = (folder / "joint_pos.csv").read_text().splitlines()[0]
    assert header.split(",") == list(ISAACLAB_JOINTS)
    assert (folder / "body_quat.csv").read_text().startswith("pelvis_w,pelvis_x,pelvis_y,pelvis_z,")
    assert result.clips[0].fps == 50.0
    dropped = json.loads((folder.parent / "manifest.json").read_text())["layout"]["dropped_joints"]
    assert len(dropped) == len(robot.joint_names) - 29 and all("hand" in j for j in dropped)


def _table(folder, name: str) -> np.ndarray:
    return np.loadtxt(folder / name, delimiter=",", skiprows=1)


def test_joints_and_tracked_bodies_round_trip(exported):
    robot, motion, _, folder = exported
    joints = _table(folder, "joint_pos.csv")
    t = len(joints)
    pos = _table(folder, "body_pos.csv").reshape(t, len(TRACKED_BODIES), 3)
    quat = _table(folder, "body_quat.csv").reshape(t, len(TRACKED_BODIES), 4)
    assert joints.shape == (101, 29) and t == 101
    t_src, t_new = np.arange(motion.num_frames) / motion.fps, np.arange(t) / 50.0
    knee = ISAACLAB_JOINTS.index("left_knee_joint")
    assert np.abs(joints[:, knee] - np.interp(t_new, t_src, motion.column("left_knee_joint"))).max() <= POS_TOL
    assert_bodies_match(robot, pos[:, 0], quat[:, 0], joints, ISAACLAB_JOINTS, TRACKED_BODIES, pos, quat)
    assert_unit_and_continuous(quat)
    assert np.abs(_table(folder, "joint_vel.csv") - fd(joints, 50.0)).max() < 1e-5


def test_a_robot_without_the_g1_joints_or_another_rate_is_refused(robot, g1_spec, tmp_path):
    from harmon.export.sonic import SONIC

    with pytest.raises(FormatRobotError, match="29 body joints; this robot lacks"):
        SONIC.check(robot)
    g1 = load_robot(str(g1_spec))
    with pytest.raises(InputError, match="sonic clips play at 50 Hz"):
        export(motion_folder(tmp_path / "turn", g1_motion(g1)), tmp_path / "out", "sonic", robot=g1, fps=30.0)
    assert not (tmp_path / "out").exists()
