"""The robot registry: robots are data, every entry loads, groups and limits are the URDF's."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import UnknownNameError
from harmon.robots import available, get_spec, load_robot

GROUP_SIZES = {"legs": 12, "waist": 3, "head": 3, "left_arm": 7, "right_arm": 7, "left_hand": 6, "right_hand": 6}


@pytest.mark.parametrize("name", available())
def test_every_registered_robot_loads_with_its_groups(name):
    robot = load_robot(name)
    assert robot.urdf_path.is_file()
    for group, size in GROUP_SIZES.items():
        assert len(robot.group_indices(group)) == size
    # every movable joint is listed, mimic joints included; those follow a rule from the URDF
    assert len(robot.joint_names) == 54 and len(robot.mimic) == 10
    assert set(robot.actuated_names) >= set(robot.spec.groups["left_hand"])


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


def test_standing_robot_keypoints_are_where_a_gr1_has_them(robot):
    q = robot.to_q(np.array([0, 0, 0.923]), np.array([1.0, 0, 0, 0]), robot.neutral_joint_pos())
    frames = [robot.spec.keypoints[k] for k in ("left_foot", "head", "left_hand", "right_hand")]
    pos, _ = robot.frame_placements(q, frames)
    left_foot, head, left_hand, right_hand = pos[0]
    assert left_foot[2] - robot.spec.sole_offset == pytest.approx(0.0, abs=0.002)  # sole on the floor
    assert 1.5 < head[2] < 1.65  # head pitch joint height [m]
    assert left_hand[1] > 0.15 and right_hand[1] < -0.15  # +y is the robot's left


def test_readme_robot_table_matches_the_registry():
    from pathlib import Path

    readme = Path(__file__).resolve().parents[1] / "README.md"
    section = readme.read_text().split("## Robots", 1)[1].split("\n## ", 1)[0]
    listed = {line.split("|")[1].strip().strip("`") for line in section.splitlines() if line.startswith("| `")}
    assert listed == set(available())
