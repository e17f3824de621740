"""The floor limit: rows match finite differences of the sole corners' heights, a step that obeys
them keeps the soles above the floor, a swinging sole above its clearance."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from harmon.retarget.floor import sole_corners
from harmon.retarget.retarget import get_retargeter
from tests.ik_cases import context, directional_derivative, random_q


@pytest.fixture(scope="module")
def retargeter(robot):
    return get_retargeter(robot)


def test_rows_match_finite_differences_of_the_corner_heights(retargeter):
    limit, kin, model = retargeter.limit("floor"), retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = random_q(model, rng)
        frame = context(retargeter, q, clearance=(0.0, 0.02))
        kin.update(q)
        rows, _ = limit.compute_qp_inequalities(kin, frame)
        direction = rng.normal(size=model.nv)
        numeric = directional_derivative(kin, model, q, lambda frame=frame: limit.values(kin, frame), direction)
        assert np.allclose(rows @ direction, numeric, atol=1e-5 * max(1.0, np.abs(numeric).max()))


def test_values_are_the_corners_heights_below_their_least_height(retargeter, robot):
    limit, kin, model = retargeter.limit("floor"), retargeter.kinematics, retargeter.model
    q = random_q(model, np.random.default_rng(8))
    kin.update(q)
    values = limit.values(kin, context(retargeter, q, clearance=(0.0, 0.02)))  # (8,) [m]
    k = kin.index(robot.spec.foot_frames[1])
    right = sole_corners(robot, kin.pos[k][None], kin.rot[k][None])[0, :, 2]  # (4,) [m]
    assert np.allclose(values[4:], 0.02 - right)


def test_a_step_that_would_push_a_sole_through_the_floor_is_forbidden(retargeter):
    limit, kin, model = retargeter.limit("floor"), retargeter.kinematics, retargeter.model
    q = pin.neutral(model)
    kin.update(q)
    lowest = -limit.values(kin, context(retargeter, q)).max()
    q[2] -= lowest - 0.02  # soles 2 cm above the floor
    kin.update(q)
    rows, bound = limit.compute_qp_inequalities(kin, context(retargeter, q))
    down = np.zeros(model.nv)
    down[2] = -0.05  # the base 5 cm down (free-flyer tangent: local frame, upright here)
    assert np.any(rows @ down > bound)
    down[2] = -0.009  # less than half the 2 cm gap
    assert np.all(rows @ down <= bound + 1e-12)
    # a swinging foot with a 2 cm clearance may not come down at all; one already below must rise
    rows, bound = limit.compute_qp_inequalities(kin, context(retargeter, q, clearance=(0.03, 0.02)))
    assert np.all(bound[4:] >= -1e-12) and np.all(rows[4:] @ down > bound[4:] - 1e-12)
    assert np.all(bound[:4] < 0)  # the left sole, 1 cm under its 3 cm clearance, must come up
