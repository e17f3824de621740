"""The IK's limits: each Jacobian row matches finite differences of what it limits, and a step
that obeys the inequalities keeps the robot inside its joint range, speed budget and above the floor."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from harmon.retarget.limits import ConfigurationLimit, FloorLimit, FrameVelocityLimit
from harmon.retarget.retarget import get_retargeter

DT = 1.0 / 30.0


@pytest.fixture(scope="module")
def retargeter(robot):
    return get_retargeter(robot)


def _random_q(model, rng) -> np.ndarray:
    """A configuration inside the joint limits, tilted and lifted, feet around the floor."""
    q = pin.neutral(model)
    lo, hi = model.lowerPositionLimit[7:], model.upperPositionLimit[7:]
    q[7:] = lo + (hi - lo) * rng.uniform(0.2, 0.8, size=len(lo))
    q[:3] = [0.1, -0.2, 0.85]
    quat = pin.Quaternion(pin.rpy.rpyToMatrix(*rng.uniform(-0.3, 0.3, size=3)))
    q[3:7] = quat.coeffs()
    return q


def _limits(retargeter):
    return {
        "configuration": retargeter.configuration_limit,
        "velocity": retargeter.velocity_limit,
        "floor": retargeter.floor_limit,
    }


@pytest.mark.parametrize("name", ["configuration", "velocity", "floor"])
def test_limit_jacobian_matches_finite_differences(retargeter, name):
    limit = _limits(retargeter)[name]
    kin, model = retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = _random_q(model, rng)
        start = pin.integrate(model, q, rng.normal(scale=0.05, size=model.nv))
        kin.update(q)
        g_rows, _ = limit.compute_qp_inequalities(kin, start, DT)
        direction = rng.normal(size=model.nv)
        eps = 1e-6
        kin.update(pin.integrate(model, q, eps * direction))
        plus = limit.values(kin, start, DT)
        kin.update(pin.integrate(model, q, -eps * direction))
        minus = limit.values(kin, start, DT)
        numeric = (plus - minus) / (2 * eps)
        assert np.allclose(g_rows @ direction, numeric, atol=1e-5 * max(1.0, np.abs(numeric).max())), name


def test_limit_constants_are_built_once_and_calls_leave_no_state(retargeter):
    kin, model = retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(4)
    q = _random_q(model, rng)
    kin.update(q)
    limit = retargeter.velocity_limit
    a = limit.compute_qp_inequalities(kin, q, DT)
    other = pin.integrate(model, q, rng.normal(scale=0.1, size=model.nv))
    limit.compute_qp_inequalities(kin, other, DT)  # another frame's start in between
    b = limit.compute_qp_inequalities(kin, q, DT)
    assert a[0] is b[0]  # the same constant selection matrix
    assert np.array_equal(a[1], b[1])


def test_velocity_budget_is_the_urdf_limit_times_dt_around_the_frame_start(retargeter):
    kin, model = retargeter.kinematics, retargeter.model
    q = _random_q(model, np.random.default_rng(5))
    kin.update(q)
    lower, upper = retargeter.velocity_limit.bounds(kin, q, DT)
    speed = model.velocityLimit[retargeter.velocity_limit.indices]
    assert np.allclose(upper, 0.99 * speed * DT) and np.allclose(lower, -0.99 * speed * DT)
    # half of the budget used by an earlier iteration of the same frame
    moved = np.zeros(model.nv)
    moved[retargeter.velocity_limit.indices] = 0.5 * 0.99 * speed * DT
    kin.update(pin.integrate(model, q, moved))
    lower, upper = retargeter.velocity_limit.bounds(kin, q, DT)
    assert np.allclose(upper, 0.5 * 0.99 * speed * DT) and np.allclose(lower, -1.5 * 0.99 * speed * DT)


def test_configuration_bounds_never_exclude_standing_still(retargeter):
    kin, model = retargeter.kinematics, retargeter.model
    q = pin.neutral(model)
    q[7:] = model.upperPositionLimit[7:] + 0.01  # every joint a little past its upper limit
    kin.update(q)
    lower, upper = retargeter.configuration_limit.bounds(kin, q, DT)
    assert np.all(lower <= 0.0) and np.all(upper >= 0.0)
    assert np.all(lower < 0.0)  # the way back into the range stays open


def test_floor_rows_stop_a_step_that_would_push_a_sole_through_the_floor(retargeter, robot):
    kin, model = retargeter.kinematics, retargeter.model
    q = pin.neutral(model)
    kin.update(q)
    lowest = -retargeter.floor_limit.values(kin, q, DT).min()
    q[2] -= lowest - 0.02  # soles 2 cm above the floor
    kin.update(q)
    rows, bound = retargeter.floor_limit.compute_qp_inequalities(kin, q, DT)
    down = np.zeros(model.nv)
    down[2] = -0.05  # the base 5 cm down (free-flyer tangent: local frame, upright here)
    assert np.any(rows @ down > bound)  # forbidden
    down[2] = -0.009  # less than half the 2 cm gap
    assert np.all(rows @ down <= bound + 1e-12)
    assert isinstance(retargeter.floor_limit, FloorLimit)
    assert isinstance(retargeter.configuration_limit, ConfigurationLimit)
    assert isinstance(retargeter.velocity_limit, FrameVelocityLimit)
