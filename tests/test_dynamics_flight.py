"""Ballistic flights: the corrected CoM falls freely between take-off and landing, and meets the stance."""

from __future__ import annotations

import numpy as np

from harmon.dynamics.flight import ballistic_correction
from harmon.quality.dynamics import ballistic_error

FPS = 30.0


def test_a_flight_held_level_becomes_a_parabola_between_take_off_and_landing():
    t = np.arange(60) / FPS
    com = np.column_stack([0.5 * t, np.zeros_like(t), np.full_like(t, 0.8)])  # a hover, not a jump
    flight = np.zeros(60, dtype=bool)
    flight[25:35] = True
    corrected = com + ballistic_correction(com, flight, FPS)
    assert ballistic_error(com, FPS, flight) > 0.005
    assert ballistic_error(corrected, FPS, flight) < 1e-9
    assert np.allclose(corrected[[24, 35]], com[[24, 35]])  # take-off and landing where they were
    assert np.allclose(corrected[:10], com[:10]) and np.allclose(corrected[-10:], com[-10:])
    # the stance before the flight takes up most of the arc's take-off speed (1.6 m/s up)
    v = np.diff(corrected[:, 2]) * FPS
    assert v[24] > 1.5 and abs(v[24] - v[23]) < 0.35 * v[24]


def test_a_ballistic_flight_is_left_as_it_is():
    t = np.arange(40) / FPS
    com = np.column_stack([t, 0.1 * t, 0.9 + 1.5 * t - 0.5 * 9.81 * t * t])
    flight = np.zeros(40, dtype=bool)
    flight[5:30] = True
    assert np.abs(ballistic_correction(com, flight, FPS)).max() < 1e-9
