"""The robot registry: robots are data, every entry loads, groups and limits are the URDF's."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import UnknownNameError
from harmon.robots import available, get_spec, load_robot


@pytest.mark.parametrize("name", available())
def test_every_registered_robot_loads_with_what_its_spec_expects(name):
    robot = load_robot(name)
    expect = robot.spec.expect
    assert robot.urdf_path.is_file()
    assert expect.groups, f"{name}: the spec's [expect] table names no group sizes"
    for group, size in expect.groups.items():
        assert len(robot.group_indices(group)) == size, group
    # every movable joint is listed, mimic joints included; those follow a rule from the URDF
    assert len(robot.joint_names) == expect.movable_joints
    assert len(robot.mimic) == expect.mimic_joints
    assert set(robot.actuated_names) >= set(robot.spec.groups["left_hand"])
    # standing straight, the head keypoint is as high as the spec says and +y is the robot's left
    feet, _ = robot.frame_placements(
        robot.to_q(np.zeros(3), np.array([1.0, 0, 0, 0]), robot.neutral_joint_pos()), list(robot.spec.foot_frames)
    )
    lift = robot.spec.sole_offset - feet[0, :, 2].min()
    q = robot.to_q(np.array([0, 0, lift]), np.array([1.0, 0, 0, 0]), robot.neutral_joint_pos())
    keys = robot.spec.keypoints
    pos, _ = robot.frame_placements(q, [keys["head"], keys["left_hand"], keys["right_hand"]])
    if expect.head_height is not None:
        low, high = expect.head_height
        assert low < pos[0, 0, 2] < high
    assert pos[0, 1, 1] > 0.1 and pos[0, 2, 1] < -0.1


def test_registry_lists_both_gr1_versions():
    assert {"gr1t1", "gr1t2"} <= set(available())


def test_unknown_robot_names_the_valid_ones():
    with pytest.raises(UnknownNameError) as info:
        get_spec("gr7")
    assert "gr1t1" in str(info.value) and "gr7" in str(info.value)


def test_limits_come_from_the_urdf(robot):
    knee = robot.index("left_knee_pitch_joint")
    assert robot.lower[knee] == pytest.approx(-0.09) and robot.upper[knee] == pytest.approx(1.92)
    assert robot.velocity[knee] == pytest.approx(37.38)
    # finger joints have no URDF velocity: the documented default applies
    index = robot.index("R_index_proximal_joint")
    assert robot.velocity[index] == pytest.approx(robot.spec.default_finger_velocity)


def test_mimic_rule_bends_the_finger_tip_with_its_base(robot):
    q = robot.neutral_joint_pos()
    q[robot.index("L_index_proximal_joint")] = -1.0
    q = robot.apply_mimic(q)
    assert q[robot.index("L_index_intermediate_joint")] == pytest.approx(-0.975)
    assert q[robot.index("L_thumb_distal_joint")] == pytest.approx(0.0)


def test_standing_gr1_puts_its_soles_on_the_floor_at_the_documented_pelvis_height(robot):
    q = robot.to_q(np.array([0, 0, 0.923]), np.array([1.0, 0, 0, 0]), robot.neutral_joint_pos())
    pos, _ = robot.frame_placements(q, [robot.spec.keypoints["left_foot"]])
    assert pos[0, 0, 2] - robot.spec.sole_offset == pytest.approx(0.0, abs=0.002)  # sole on the floor


def test_readme_robot_table_matches_the_registry():
    from pathlib import Path

    readme = Path(__file__).resolve().parents[1] / "README.md"
    section = readme.read_text().split("## Robots", 1)[1].split("\n## ", 1)[0]
    listed = {line.split("|")[1].strip().strip("`") for line in section.splitlines() if line.startswith("| `")}
    assert listed == set(available())
