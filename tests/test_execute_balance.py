"""Standing balance: CoM and ZMP margins against the support polygon of the feet."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.execute.balance import balance_report, center_of_mass, signed_margin, sole_corners, support_polygon
from harmon.execute.locomotion import Segment
from harmon.robots import load_robot
from harmon.types import RobotMotion
from tests.robot_motions import make_motion, standing_joints

ROBOT = load_robot("gr1t1")


def test_signed_margin_is_positive_inside_and_negative_outside():
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    assert signed_margin(np.array([0.5, 0.5]), square) == pytest.approx(0.5)
    assert signed_margin(np.array([0.9, 0.5]), square) == pytest.approx(0.1)
    assert signed_margin(np.array([1.5, 0.5]), square) == pytest.approx(-0.5)
    assert signed_margin(np.array([2.0, 2.0]), square) == pytest.approx(-np.sqrt(2))


def test_standing_robot_has_both_soles_on_the_floor_and_com_between_them():
    motion = make_motion(standing_joints(10), fps=50.0)
    corners = sole_corners(ROBOT, motion)
    assert np.allclose(corners[..., 2], 0.0, atol=0.01)  # soles flat on z = 0
    poly = support_polygon(corners[0], 0.02)
    com = center_of_mass(ROBOT, motion)[0]
    assert 0.5 < com[2] < 1.0  # a plausible CoM height for the GR1
    assert signed_margin(com[:2], poly) > 0.03


def _bowing(waist: float, arms: float = 0.0, hips: float = 0.0) -> RobotMotion:
    """The standing robot bending forward at the waist and hips, arms reaching forward [rad]."""
    q = standing_joints(50)
    q[:, ROBOT.index("waist_pitch_joint")] = waist
    for side in ("left", "right"):
        q[:, ROBOT.index(f"{side}_shoulder_pitch_joint")] = arms
        q[:, ROBOT.index(f"{side}_hip_pitch_joint")] += hips
        q[:, ROBOT.index(f"{side}_ankle_pitch_joint")] -= hips
    return make_motion(q, fps=50.0)


def test_bowing_and_reaching_forward_moves_the_com_out_over_the_toes():
    segment = (Segment("stand", 0.0, 0.98),)
    up = balance_report(ROBOT, make_motion(standing_joints(50), fps=50.0), segment)["standing_segments"][0]
    bow = balance_report(ROBOT, _bowing(1.1, arms=-1.5), segment)["standing_segments"][0]
    deep = balance_report(ROBOT, _bowing(1.2, arms=-1.5, hips=-0.5), segment)["standing_segments"][0]
    assert up["com_inside_share"] == 1.0 and up["com_margin_min_cm"] > 3.0
    assert bow["com_inside_share"] == 1.0  # a bow with the arms forward still stands
    ahead = (
        center_of_mass(ROBOT, _bowing(1.1, arms=-1.5))[0, 0]
        - center_of_mass(ROBOT, make_motion(standing_joints(2)))[0, 0]
    )
    assert ahead > 0.05  # but its CoM moved more than 5 cm toward the toes
    assert deep["com_margin_min_cm"] < -5.0 and deep["com_inside_share"] == 0.0


def test_zmp_moves_against_the_com_acceleration():
    fps = 50.0
    t = np.arange(100) / fps
    xy = np.column_stack([0.03 * np.sin(2 * np.pi * 1.5 * t), np.zeros_like(t)])  # pelvis shaken back and forth
    motion = make_motion(standing_joints(len(t)), xy, None, fps)
    report = balance_report(ROBOT, motion, (Segment("stand", 0.0, t[-1]),))["standing_segments"][0]
    still = balance_report(ROBOT, make_motion(standing_joints(len(t)), fps=fps), (Segment("stand", 0.0, t[-1]),))
    assert report["zmp_margin_min_cm"] < still["standing_segments"][0]["zmp_margin_min_cm"] - 1.0
