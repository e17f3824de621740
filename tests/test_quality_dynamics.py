"""Dynamic consistency on motions whose answer is known: standing needs nothing, a robot held with its
centre of mass beyond its sole needs the wrench statics says, a free fall needs nothing and is
ballistic, a body pushed along needs F = m a."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from harmon.dynamics.standing import standing_com_height
from harmon.quality.dynamics import dynamics_quality
from harmon.quality.sample import MotionSample
from tests.dynamics_motions import GRAVITY, LIFTED, fall, held, pose


def _quality(robot, motion):
    return dynamics_quality(MotionSample.of(motion, robot))


def _com(robot, motion, t: int = 0) -> np.ndarray:
    q = robot.to_q(motion.root_pos[t], motion.root_quat[t], robot.reorder(motion)[t])
    return pin.centerOfMass(robot.model, robot.model.createData(), q)


def _left_sole(robot, motion, t: int = 0) -> np.ndarray:
    """(4, 3) [m] world corners of the left sole at frame ``t``."""
    sample = MotionSample.of(motion, robot)
    return sample.corners[t, 0]


def test_standing_still_needs_no_push_and_keeps_the_zmp_inside(robot):
    quality = _quality(robot, held(robot, robot.neutral_joint_pos()))
    assert quality.external_force_mean_pct < 0.1
    assert quality.external_force_over_5pct_share == 0.0
    assert quality.contact_frames == 45 and quality.zmp_outside_share == 0.0
    assert quality.flight_frames == 0 and quality.single_support_frames == 0


def test_on_one_leg_with_the_centre_of_mass_beyond_the_sole_needs_the_static_push(robot):
    motion = held(robot, pose(robot, **LIFTED))
    quality = _quality(robot, motion)
    com = _com(robot, motion)
    inner_edge = _left_sole(robot, motion)[:, 1].min()
    d = inner_edge - com[1]  # [m] the CoM this far beside the stance sole
    assert d > 0.05
    # the best forces at the sole's inner edge leave, with k = d / h and a = CoM height / h,
    # kappa = k^2 / (1 + a^2) and a residual of m g sqrt(kappa / (1 + kappa)) (see harmon.dynamics.wrench)
    h = standing_com_height(robot)
    kappa = (d / h) ** 2 / (1.0 + (com[2] / h) ** 2)
    expected = 100.0 * np.sqrt(kappa / (1.0 + kappa))
    assert quality.external_force_mean_pct == pytest.approx(expected, rel=0.02)
    assert quality.single_support_frames == motion.num_frames
    assert quality.com_over_stance_share == 0.0
    assert quality.zmp_outside_share == 1.0


def test_on_one_leg_with_the_centre_of_mass_over_the_sole_needs_nothing(robot):
    lo, hi = 0.0, 0.3  # [rad] roll of the stance leg that brings the CoM over the sole's centre line
    for _ in range(30):
        roll = 0.5 * (lo + hi)
        motion = held(robot, pose(robot, **LIFTED, left_hip_roll_joint=-roll, left_ankle_roll_joint=roll))
        sole = _left_sole(robot, motion)
        if _com(robot, motion)[1] < sole[:, 1].mean():
            lo = roll
        else:
            hi = roll
    quality = _quality(robot, motion)
    assert quality.external_force_mean_pct < 0.1
    assert quality.zmp_outside_share == 0.0
    assert quality.com_over_stance_share == 1.0


def test_a_free_fall_needs_no_push_and_is_ballistic(robot):
    motion = fall(robot)
    quality = _quality(robot, motion)
    assert quality.flight_frames == motion.num_frames and quality.contact_frames == 0
    assert quality.external_force_mean_pct < 0.1
    assert quality.flight_ballistic_error_cm < 0.01


def test_a_body_pushed_along_needs_what_f_equals_m_a_says(robot):
    accel = 2.0  # [m/s^2] horizontally, while falling freely
    motion = fall(robot, accel_x=accel)
    quality = _quality(robot, motion)
    assert quality.external_force_mean_pct == pytest.approx(100.0 * accel / GRAVITY, rel=0.01)
    assert quality.external_force_over_20pct_share == 1.0
    # x = a t^2 / 2 departs from its best straight line by a T^2 / 12 at the ends
    duration = motion.duration
    assert quality.flight_ballistic_error_cm == pytest.approx(100.0 * accel * duration**2 / 12.0, rel=0.1)
