"""Where the feet can push: sole rectangles from the collision primitives, ankle-torque limits,
the leg chains the controller needs, and what standing on one foot takes."""

from __future__ import annotations

import pytest

from harmon.execute.physics.control_model import build_control_model
from harmon.execute.physics.legs import UnsupportedRobotError, legs_of
from harmon.execute.physics.single_support import one_foot_stance
from harmon.execute.physics.support import foot_support
from harmon.robots import load_robot
from harmon.robots.model import RobotModel

GR1 = load_robot("gr1t1")
GR1_MASS = 53.71  # [kg] URDF total


def test_gr1_sole_is_the_bottom_lines_of_its_two_cylinders():
    left, right = legs_of(GR1)
    support = foot_support(GR1, left, margin=0.8, mass=GR1_MASS)
    sole = support.sole
    assert (sole.x0, sole.x1) == pytest.approx((-0.07, 0.17), abs=1e-3)  # cylinders 0.24 m long
    assert (sole.y0, sole.y1) == pytest.approx((-0.02, 0.02), abs=1e-3)  # their axes 4 cm apart
    assert support.sole_z == pytest.approx(-0.055, abs=1e-3)
    assert support.contact.length == pytest.approx(0.8 * 0.24, abs=1e-3)
    assert right.foot == "right_foot_roll_link" and [a.axis for a in left.ankles] == ["pitch", "roll"]


def test_gr1t1_ankle_pitch_holds_the_zmp_within_3_cm_of_the_ankle():
    support = foot_support(GR1, legs_of(GR1)[0], margin=0.8, mass=GR1_MASS)
    reach = 15.0 / (GR1_MASS * 9.81)  # [m] 15 N m ankle pitch over the weight
    assert (support.zmp.x0, support.zmp.x1) == pytest.approx((-reach, reach), abs=1e-4)
    assert support.zmp.width == pytest.approx(support.contact.width)  # ankle roll (30 N m) allows more


def test_a_leg_with_a_joint_outside_the_legs_group_is_refused_in_one_line():
    legs = tuple(j for j in GR1.spec.groups["legs"] if j != "left_ankle_roll_joint")
    spec = GR1.spec.model_copy(update={"groups": {**GR1.spec.groups, "legs": legs}})
    with pytest.raises(UnsupportedRobotError, match="left leg has 6 joints .* all in groups.legs"):
        legs_of(RobotModel(spec))


def test_standing_on_one_foot_needs_more_than_the_gr1t1_hip_roll_has_but_not_the_gr1t2s():
    loads = {}
    for name in ("gr1t1", "gr1t2"):
        control = build_control_model(load_robot(name))
        loads[name] = one_foot_stance(control, "right")
    assert loads["gr1t1"].joint == "right_hip_roll_joint" and loads["gr1t1"].ratio > 1.0  # 48 N m effort
    assert loads["gr1t2"].ratio < 0.8  # 84 N m


def test_walking_numbers_come_from_the_legs_unless_the_spec_sets_them():
    control = build_control_model(GR1)
    assert control.leg_length == pytest.approx(0.896, abs=0.005)  # hip roll joint to sole
    assert control.stance_width == pytest.approx(0.212, abs=0.005)  # the feet under the hips
    assert control.walking.length("step_length") == pytest.approx(0.12)  # the GR1T1 spec's own
    assert control.walking.length("step_height") == pytest.approx(0.055 * control.leg_length)
    assert 0.78 < control.walk_height < 0.83 < control.top_height < 0.85  # knees 0.7 and 0.25 rad
