"""Finite-difference velocities: central differences for vectors, on SO(3) for rotations."""

from __future__ import annotations

import numpy as np

from harmon.export.velocity import angular_velocity, vector_rate
from harmon.geometry import unit


def _turn(axis: np.ndarray, rate: float, fps: float, frames: int) -> np.ndarray:
    """(T, 4) wxyz orientations turning at ``rate`` [rad/s] about the world ``axis``, from a tilted start."""
    start = unit(np.array([0.9, 0.3, -0.2, 0.25]))
    angle = rate * np.arange(frames) / fps
    step = np.column_stack([np.cos(angle / 2), np.sin(angle / 2)[:, None] * axis[None, :]])
    w1, v1 = step[:, 0], step[:, 1:]
    w2, v2 = start[0], start[1:]
    return np.column_stack([w1 * w2 - v1 @ v2, w1[:, None] * v2 + w2 * v1 + np.cross(v1, v2)])


def test_a_constant_turn_has_its_rate_at_every_frame_ends_included():
    axis = unit(np.array([0.2, -0.5, 0.8]))
    quat = _turn(axis, rate=3.0, fps=50.0, frames=40)
    omega = angular_velocity(quat, 50.0)
    assert np.abs(omega - 3.0 * axis).max() < 1e-9


def test_sign_flipped_quaternions_give_the_same_angular_velocity():
    axis = np.array([0.0, 0.0, 1.0])
    quat = _turn(axis, rate=-6.0, fps=30.0, frames=30)
    flipped = quat.copy()
    flipped[::3] *= -1.0
    assert np.abs(angular_velocity(flipped, 30.0) - angular_velocity(quat, 30.0)).max() < 1e-9


def test_vector_rate_is_exact_for_a_quadratic_inside_and_first_order_at_the_ends():
    t = np.arange(20) / 10.0
    x = np.column_stack([t**2, 3.0 * t])
    rate = vector_rate(x, 10.0)
    assert np.abs(rate[1:-1, 0] - 2.0 * t[1:-1]).max() < 1e-9
    assert np.abs(rate[:, 1] - 3.0).max() < 1e-9


def test_a_single_frame_stands_still():
    assert np.array_equal(vector_rate(np.ones((1, 3)), 50.0), np.zeros((1, 3)))
    assert np.array_equal(angular_velocity(np.array([[1.0, 0, 0, 0]]), 50.0), np.zeros((1, 3)))
