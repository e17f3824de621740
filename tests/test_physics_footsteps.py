"""Footsteps from a commanded pelvis path, inside the step limits."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from harmon.execute.physics.footsteps import clip_step, compose, plan_footsteps, relative
from harmon.robots.spec_parts import Walking

LIMITS = Walking().for_leg(0.9)
SPACING = 0.21  # [m]
FEET = {"left": np.array([0.0, 0.105, 0.0]), "right": np.array([0.0, -0.105, 0.0])}


def test_a_step_is_clipped_to_length_width_and_turn_and_never_crosses_the_other_foot():
    step = clip_step(np.array([0.6, 0.5, 1.0]), "left", SPACING, LIMITS)
    assert step[0] == pytest.approx(LIMITS.length("step_length"))
    assert step[1] == pytest.approx(SPACING + LIMITS.length("step_width"))
    assert step[2] == pytest.approx(LIMITS.step_yaw)
    crossing = clip_step(np.array([-0.5, 0.0, 0.0]), "right", SPACING, LIMITS)  # right foot onto the left's
    assert crossing[0] == pytest.approx(-LIMITS.length("step_back")) and crossing[1] < -SPACING + 0.03


def test_two_metres_forward_end_with_both_feet_beside_the_final_pose():
    speed, duration = 0.4, 5.0

    def path(t: float) -> np.ndarray:
        return np.array([min(speed * t, 2.0), 0.0, 0.0])

    steps = plan_footsteps(path, duration, FEET, np.zeros(3), LIMITS, SPACING, max_extra=12)
    sides = [s.side for s in steps]
    assert all(a != b for a, b in itertools.pairwise(sides[1:]))  # they alternate
    for before, step in itertools.pairwise(steps[1:]):
        gap = relative(before.pose, step.pose)
        assert gap[0] <= LIMITS.length("step_length") + 1e-9
    last = {s.side: s.pose for s in steps}
    for side, foot in FEET.items():
        assert np.hypot(*(last[side][:2] - compose(path(duration), foot)[:2])) < 0.02


def test_a_turn_in_place_starts_with_the_foot_on_the_turning_side():
    def path(t: float) -> np.ndarray:
        return np.array([0.0, 0.0, min(0.8 * t, np.pi / 2)])

    steps = plan_footsteps(path, 3.0, FEET, np.zeros(3), LIMITS, SPACING, max_extra=12)
    assert steps[2].side == "left"  # counter-clockwise: the left foot leads
    assert steps[-1].pose[2] == pytest.approx(np.pi / 2, abs=np.deg2rad(3.0))
