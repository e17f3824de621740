"""Foot contact metrics: still soles pass, soles dragged along the floor slide, lowered soles penetrate."""

from __future__ import annotations

from harmon.quality.feet import foot_quality
from harmon.quality.sample import MotionSample
from tests.quality_motions import shifted, standing


def _feet(robot, motion):
    return foot_quality(MotionSample.of(motion, robot))


def test_standing_soles_touch_and_do_not_slide(robot):
    result, _ = standing()
    feet = _feet(robot, result.motion)
    assert feet.contact_frames == 2 * result.motion.num_frames
    assert feet.sliding_share == 0.0 and feet.sliding_max_speed < 0.01
    assert feet.penetration_share == 0.0


def test_soles_dragged_along_the_floor_slide_at_the_drag_speed(robot):
    result, _ = standing()
    feet = _feet(robot, shifted(result.motion, velocity=(0.5, 0.0, 0.0)))
    assert feet.sliding_share == 1.0
    assert abs(feet.sliding_max_speed - 0.5) < 0.01


def test_slow_drags_and_lifted_soles_are_not_sliding(robot):
    result, _ = standing()
    assert _feet(robot, shifted(result.motion, velocity=(0.2, 0.0, 0.0))).sliding_share == 0.0
    lifted = _feet(robot, shifted(result.motion, velocity=(1.0, 0.0, 0.0), offset=(0.0, 0.0, 0.01)))
    assert lifted.contact_frames == 0 and lifted.sliding_share == 0.0


def test_lowered_soles_penetrate_by_the_amount_lowered(robot):
    result, _ = standing()
    feet = _feet(robot, shifted(result.motion, offset=(0.0, 0.0, -0.02)))
    assert feet.penetration_share == 1.0
    assert abs(feet.penetration_max_cm - 2.0) < 0.05
