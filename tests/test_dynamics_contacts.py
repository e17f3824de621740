"""Contact detection: height and speed of the sole, with hysteresis, and the corners that carry load."""

from __future__ import annotations

import numpy as np

from harmon.dynamics.contacts import detect_contacts, hysteresis, loaded_corners, runs


def test_a_sole_resting_within_a_centimetre_stays_in_contact():
    height = np.array([0.0, 0.003, 0.008, 0.008, 0.012, 0.008])  # [m]
    assert hysteresis(height, np.zeros(6)).tolist() == [True, True, True, True, False, False]


def test_a_sole_hovering_above_the_entry_height_never_lands():
    assert not hysteresis(np.full(5, 0.007), np.zeros(5)).any()


def test_a_fast_sole_is_not_in_contact_even_on_the_floor():
    speed = np.array([0.0, 0.5, 0.7, 0.2])  # [m/s]
    assert hysteresis(np.zeros(4), speed).tolist() == [True, True, False, True]
    both = detect_contacts(np.zeros((4, 2)), np.column_stack([speed, np.zeros(4)]))
    assert both[:, 1].all() and not both[2, 0]


def test_a_tilted_sole_carries_load_on_its_low_edge_only():
    flat = np.array([[0.0, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 0.1, 0.0], [0.2, 0.1, 0.0]])
    toe_down = flat.copy()
    toe_down[[0, 2], 2] = 0.05  # heel raised 5 cm
    corners = np.stack([flat, toe_down])[None]  # (1, 2, 4, 3)
    loaded = loaded_corners(corners, np.array([[True, True]]))
    assert loaded[0, 0].all() and loaded[0, 1].tolist() == [False, True, False, True]


def test_runs_are_the_stretches_of_true():
    assert runs(np.array([1, 1, 0, 1, 0, 0, 1], dtype=bool)) == [(0, 2), (3, 4), (6, 7)]
