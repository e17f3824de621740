"""The joint position limit: rows match finite differences, bounds keep every joint in its URDF
range and never forbid standing still."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from harmon.retarget.limits import ConfigurationLimit
from harmon.retarget.retarget import get_retargeter
from tests.ik_cases import context, directional_derivative, random_q


@pytest.fixture(scope="module")
def retargeter(robot):
    return get_retargeter(robot)


def test_rows_match_finite_differences_of_the_distances_to_the_joint_limits(retargeter):
    limit, kin, model = retargeter.limit("configuration"), retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = random_q(model, rng)
        frame = context(retargeter, q)
        kin.update(q)
        rows, _ = limit.compute_qp_inequalities(kin, frame)
        direction = rng.normal(size=model.nv)
        numeric = directional_derivative(kin, model, q, lambda frame=frame: limit.values(kin, frame), direction)
        assert np.allclose(rows @ direction, numeric, atol=1e-6)


def test_a_step_within_the_bounds_stays_inside_the_urdf_range(retargeter):
    limit, kin, model = retargeter.limit("configuration"), retargeter.kinematics, retargeter.model
    q = random_q(model, np.random.default_rng(6))
    kin.update(q)
    lower, upper = limit.bounds(kin, context(retargeter, q))
    dq = np.zeros(model.nv)
    dq[limit.indices] = upper / limit.gain  # the whole distance to the upper limit: exactly at it
    moved = pin.integrate(model, q, dq)
    assert np.allclose(moved[limit.q_indices], model.upperPositionLimit[limit.q_indices])
    assert np.all(lower <= 0.0) and np.all(upper >= 0.0)


def test_bounds_never_exclude_standing_still_and_lead_back_into_the_range(retargeter):
    limit, kin, model = retargeter.limit("configuration"), retargeter.kinematics, retargeter.model
    q = pin.neutral(model)
    q[7:] = model.upperPositionLimit[7:] + 0.01  # every joint a little past its upper limit
    kin.update(q)
    lower, upper = limit.bounds(kin, context(retargeter, q))
    assert np.all(lower <= 0.0) and np.all(upper >= 0.0)
    assert np.all(lower < 0.0)  # the way back into the range stays open


def test_only_joints_with_finite_limits_are_bounded(retargeter):
    limit, model = retargeter.limit("configuration"), retargeter.model
    assert isinstance(limit, ConfigurationLimit)
    assert not np.isin(np.arange(6), limit.indices).any()  # the floating base is free
    assert len(limit.indices) == model.nv - 6  # every body joint of the GR1 has URDF limits
