"""ZMP preview control: the cart-table CoM follows a ZMP reference, moving ahead of each change."""

from __future__ import annotations

import numpy as np

from harmon.dynamics.preview import GRAVITY, preview_gains, track

FPS = 30.0
HEIGHT = 0.7  # [m]


def _step_reference(frames: int = 150, at: int = 60, size: float = 0.1) -> np.ndarray:
    ref = np.zeros((frames, 1))
    ref[at:] = size
    return ref


def test_the_cart_table_zmp_of_the_plan_follows_the_reference():
    gains = preview_gains(1.0 / FPS, HEIGHT, int(1.6 * FPS))
    ref = _step_reference()
    states = track(gains, ref)[:, 0]  # (T, 3) c, c', c''
    zmp = states[:, 0] - HEIGHT / GRAVITY * states[:, 2]
    error = np.abs(zmp - ref[:, 0])  # [m]
    near = np.abs(np.arange(len(ref)) - 60) <= 0.2 * FPS
    assert error[~near].max() < 0.002 and error[near].max() < 0.025  # a jerk-limited cart cannot jump
    assert abs(states[-1, 0] - 0.1) < 1e-3 and abs(states[-1, 1]) < 1e-3  # ends over the new ZMP, at rest


def test_the_centre_of_mass_starts_moving_before_the_reference_changes():
    gains = preview_gains(1.0 / FPS, HEIGHT, int(1.6 * FPS))
    states = track(gains, _step_reference(at=60))[:, 0]
    moving = np.flatnonzero(np.abs(states[:, 0]) > 0.005)
    assert moving[0] < 60 - 0.3 * FPS  # more than 0.3 s ahead of the step


def test_a_reference_the_motion_already_meets_asks_for_no_motion():
    gains = preview_gains(1.0 / FPS, HEIGHT, int(1.6 * FPS))
    assert np.abs(track(gains, np.zeros((90, 2)))).max() == 0.0


def test_two_axes_are_tracked_independently():
    gains = preview_gains(1.0 / FPS, HEIGHT, int(1.6 * FPS))
    both = track(gains, np.column_stack([_step_reference()[:, 0], -_step_reference()[:, 0]]))
    assert np.allclose(both[:, 0], -both[:, 1])
