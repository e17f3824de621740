"""The standing centre of mass on the inverted pendulum: its ZMP stays inside the supports."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.execute.physics.balance import GRAVITY, plan_balance
from harmon.execute.physics.config import PhysicsConfig

RATE = 50.0
BOTH = np.array([[-0.03, -0.12], [0.03, -0.12], [0.03, 0.12], [-0.03, 0.12]])  # counter-clockwise
RIGHT = np.array([[-0.03, -0.12], [0.03, -0.12], [0.03, -0.09], [-0.03, -0.09]])


def test_the_pendulum_moves_over_the_standing_foot_before_the_other_lifts():
    n = 150  # 3 s: double support, then the right foot alone from 1 s
    polygons = [BOTH if k < 50 else RIGHT for k in range(n)]
    reference = np.array([[0.0, 0.0] if k < 50 else [0.0, -0.105] for k in range(n)])
    pendulum = plan_balance(np.array([0.0, 0.0, 0.8]), np.zeros(3), reference, polygons, RATE, 0.8, PhysicsConfig())
    at_liftoff, _, _ = pendulum.at(1.0)
    assert at_liftoff[1] < -0.04  # already on its way before the lift
    for t in np.arange(1.04, 3.0, 0.04):  # inside the single support: the ZMP in the right sole
        pos, _, acc = pendulum.at(float(t))
        zmp = pos - acc * 0.8 / GRAVITY
        assert -0.12 - 1e-3 <= zmp[1] <= -0.09 + 1e-3
    final, velocity, _ = pendulum.at(3.0)
    assert final[1] == pytest.approx(-0.105, abs=0.01) and np.linalg.norm(velocity) < 0.02
