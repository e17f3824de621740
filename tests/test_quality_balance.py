"""Balance metric: standing frames keep the centre of mass over the feet; frames off the floor are not standing."""

from __future__ import annotations

from harmon.quality.balance import balance_quality
from harmon.quality.sample import MotionSample
from tests.quality_motions import shifted, standing


def test_standing_keeps_the_centre_of_mass_over_the_feet(robot):
    result, _ = standing()
    balance = balance_quality(MotionSample.of(result.motion, robot))
    assert balance.standing_frames == result.motion.num_frames
    assert balance.com_inside_share == 1.0 and balance.com_margin_min_cm > 1.0


def test_frames_off_the_floor_or_sliding_are_not_standing(robot):
    result, _ = standing()
    assert balance_quality(MotionSample.of(shifted(result.motion, offset=(0, 0, 0.05)), robot)).standing_frames == 0
    assert balance_quality(MotionSample.of(shifted(result.motion, velocity=(0.5, 0, 0)), robot)).standing_frames == 0
