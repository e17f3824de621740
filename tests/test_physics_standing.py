"""References of a standing segment: a standing foot stays put, a swing leaves from it, the
centre-of-mass height moves no faster than the feet can push and let fall."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.execute.physics.standing import held_while_down, vertical_reference


def _gliding_left_foot() -> tuple[np.ndarray, np.ndarray]:
    """Ten ticks: the motion's left foot glides 9 cm forward on the floor, then lifts at tick 6."""
    feet = np.tile(np.eye(4), (10, 2, 1, 1))
    feet[:, 0, 0, 3] = np.linspace(0.0, 0.09, 10)  # [m]
    down = np.ones((10, 2), dtype=bool)
    down[6:, 0] = False
    return feet, down


def test_a_foot_gliding_on_the_floor_in_the_motion_is_held_where_it_stood_down():
    feet, down = _gliding_left_foot()
    held = held_while_down(feet, down)
    assert np.allclose(held[:6, 0, 0, 3], 0.0)  # the standing foot does not glide
    assert np.allclose(held[:, 1], feet[:, 1])  # the other foot never moved


def test_a_swing_leaves_from_the_held_foot_and_closes_the_gap_to_the_motion_s_foot():
    feet, down = _gliding_left_foot()
    held = held_while_down(feet, down)
    gap = feet[6:, 0, 0, 3] - held[6:, 0, 0, 3]  # (4,) [m] left to close
    first_gap = feet[5, 0, 0, 3] - held[5, 0, 0, 3]  # [m] at lift-off: 5 cm
    assert first_gap == pytest.approx(0.05)
    assert np.all(np.diff(gap) < 0) and gap[0] < first_gap and gap[-1] < 0.02  # no jump at lift-off


def test_a_tilted_foot_down_is_held_flat():
    feet, down = _gliding_left_foot()
    pitch = np.deg2rad(10.0)
    feet[:, 1, :3, :3] = [[np.cos(pitch), 0, np.sin(pitch)], [0, 1, 0], [-np.sin(pitch), 0, np.cos(pitch)]]
    held = held_while_down(feet, down)
    assert np.allclose(held[:, 1, 2, 2], 1.0)


def test_the_centre_of_mass_height_moves_with_at_most_0_3_g():
    rate = 50.0
    height = np.full(100, 0.80)
    height[30:40] = 0.65  # [m] a 15 cm crouch in 0.2 s, and back
    height[40:] = 1.00  # a rise above the cap
    z = vertical_reference(height, 0.84, rate)
    accel = np.diff(z, 2) * rate**2  # [m/s^2]
    assert np.abs(accel).max() <= 0.3 * 9.81 * (1 + 1e-6)
    assert z.max() <= 0.84 + 1e-9 and z.min() > 0.65  # capped; the short crouch followed only partly
    assert z[-1] == pytest.approx(0.84, abs=1e-3)
