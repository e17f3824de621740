"""The contact schedule: double support put in where the human's contacts missed it, flights kept."""

from __future__ import annotations

import numpy as np

from harmon.dynamics.schedule import MIN_DOUBLE_SUPPORT, plan_schedule

FPS = 30.0


def _walk(gap_height: float = 0.005, gap_speed: float = 0.05, fall: float = 0.0):
    """Left stance 0-19, right stance 22-40 (a two-frame gap), feet 30 cm apart."""
    n = 41
    stance = np.zeros((n, 2), dtype=bool)
    stance[:20, 0] = True
    stance[22:, 1] = True
    pos = np.zeros((n, 2, 3))
    pos[:, 0] = [0.0, 0.1, 0.055]
    pos[:, 1] = [0.3, -0.1, 0.055]
    height = np.full((n, 2), 0.05)
    height[stance] = 0.0
    height[18:24] = gap_height
    speed = np.zeros((n, 2))
    speed[18:24] = gap_speed
    accel = np.zeros(n)
    accel[20:22] = fall
    return stance, pos, (height, speed), accel


def test_a_gap_between_steps_becomes_double_support():
    stance, pos, soles, accel = _walk()
    schedule = plan_schedule(stance, np.zeros_like(stance), accel, pos, soles, FPS)
    assert not schedule.flight.any()
    assert schedule.double_support_frames() >= round(MIN_DOUBLE_SUPPORT * FPS)
    assert schedule.contact.any(axis=1).all()  # a sole is down in every frame
    assert schedule.added.any() and not (schedule.added & stance).any()


def test_a_falling_gap_is_a_flight():
    stance, pos, soles, accel = _walk(gap_height=0.05, fall=-9.81)
    schedule = plan_schedule(stance, np.zeros_like(stance), accel, pos, soles, FPS)
    assert schedule.flight[20:22].all() and schedule.flight.sum() == 2
    assert schedule.double_support_frames() == 0


def test_soles_high_or_fast_in_the_gap_are_not_put_down():
    for kind in ({"gap_height": 0.05}, {"gap_speed": 0.5}):
        stance, pos, soles, accel = _walk(**kind)
        schedule = plan_schedule(stance, np.zeros_like(stance), accel, pos, soles, FPS)
        assert not schedule.added.any()


def test_a_brief_lift_back_to_the_same_place_never_left_the_floor():
    stance = np.zeros((30, 2), dtype=bool)
    stance[:, 1] = True
    stance[:12, 0] = True
    stance[14:, 0] = True  # two frames up, same place
    pos = np.zeros((30, 2, 3))
    pos[:, 1, 1] = -0.2
    soles = (np.zeros((30, 2)), np.zeros((30, 2)))
    schedule = plan_schedule(stance, np.zeros_like(stance), np.zeros(30), pos, soles, FPS)
    assert schedule.contact[:, 0].all()
