"""The per-frame velocity budget: rows match finite differences, the budget is the URDF limit times
dt around the frame's start, shared by the frame's iterations, and the limit keeps no state."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from harmon.retarget.retarget import get_retargeter
from tests.ik_cases import DT, context, directional_derivative, random_q


@pytest.fixture(scope="module")
def retargeter(robot):
    return get_retargeter(robot)


def test_rows_match_finite_differences_of_the_budget_left(retargeter):
    limit, kin, model = retargeter.limit("velocity"), retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = random_q(model, rng)
        frame = context(retargeter, pin.integrate(model, q, rng.normal(scale=0.05, size=model.nv)))
        kin.update(q)
        rows, _ = limit.compute_qp_inequalities(kin, frame)
        direction = rng.normal(size=model.nv)
        numeric = directional_derivative(kin, model, q, lambda frame=frame: limit.values(kin, frame), direction)
        assert np.allclose(rows @ direction, numeric, atol=1e-6)


def test_budget_is_the_urdf_limit_times_dt_around_the_frame_start(retargeter):
    limit, kin, model = retargeter.limit("velocity"), retargeter.kinematics, retargeter.model
    q = random_q(model, np.random.default_rng(5))
    kin.update(q)
    lower, upper = limit.bounds(kin, context(retargeter, q))
    speed = model.velocityLimit[limit.indices]  # [rad/s]
    assert np.allclose(upper, 0.99 * speed * DT) and np.allclose(lower, -0.99 * speed * DT)
    # half of the budget used by an earlier iteration of the same frame
    moved = np.zeros(model.nv)
    moved[limit.indices] = 0.5 * 0.99 * speed * DT
    kin.update(pin.integrate(model, q, moved))
    lower, upper = limit.bounds(kin, context(retargeter, q))
    assert np.allclose(upper, 0.5 * 0.99 * speed * DT) and np.allclose(lower, -1.5 * 0.99 * speed * DT)


def test_the_limit_keeps_no_state_and_builds_its_rows_once(retargeter):
    limit, kin, model = retargeter.limit("velocity"), retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(4)
    q = random_q(model, rng)
    kin.update(q)
    a = limit.compute_qp_inequalities(kin, context(retargeter, q))
    other = pin.integrate(model, q, rng.normal(scale=0.1, size=model.nv))
    limit.compute_qp_inequalities(kin, context(retargeter, other))  # another frame's start in between
    b = limit.compute_qp_inequalities(kin, context(retargeter, q))
    assert a[0] is b[0]  # the same constant selection matrix
    assert np.array_equal(a[1], b[1])


def test_it_is_a_speed_limit_the_ideal_chain_leaves_out(retargeter):
    assert [limit.name for limit in retargeter.limits if limit.speed_limit] == ["velocity", "acceleration"]
