"""Velocities and accelerations of sampled configurations: exact on cubic paths, body-frame for the base."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from harmon.dynamics.body import body_of
from harmon.dynamics.derivatives import derivatives, velocities


def test_cubic_paths_are_differentiated_exactly_to_their_ends():
    t = np.arange(40) / 30.0
    x = np.column_stack([2.0 * t**3 - t, 0.5 * t * t])
    v, a = derivatives(x, 30.0)
    assert np.allclose(v, np.column_stack([6.0 * t * t - 1.0, t]), atol=1e-9)
    assert np.allclose(a, np.column_stack([12.0 * t, np.ones_like(t)]), atol=1e-9)


def test_a_base_turning_steadily_has_a_constant_body_rate(robot):
    model = body_of(robot).model
    q = np.tile(pin.neutral(model), (30, 1))
    rate = 0.8  # [rad/s] about the world z axis
    for k in range(30):
        q[k, 3:7] = pin.Quaternion(pin.exp3(np.array([0.0, 0.0, rate * k / 30.0]))).coeffs()
        q[k, :3] = [0.3 * k / 30.0, 0.0, 0.9]
    v, a = velocities(model, q, 30.0)
    assert np.allclose(v[:, 5], rate, atol=1e-9) and np.allclose(a[:, 3:6], 0.0, atol=1e-9)
    speed = np.linalg.norm(v[:, :2], axis=1)  # the body-frame linear velocity turns, its size stays
    assert np.allclose(speed, 0.3, atol=1e-3)
