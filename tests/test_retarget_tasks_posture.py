"""The posture task: its error is the joints' distance to the reference, its Jacobian the identity."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from harmon.retarget.retarget import get_retargeter
from harmon.retarget.tasks import PostureTask
from tests.ik_cases import context, directional_derivative, objectives, random_q


@pytest.fixture(scope="module")
def retargeter(robot):
    return get_retargeter(robot)


def test_error_is_the_distance_to_the_reference_and_the_jacobian_matches_finite_differences(retargeter):
    kin, model = retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(0)
    reference = random_q(model, rng)
    cost = np.r_[np.zeros(6), np.ones(model.nv - 6)]
    task = PostureTask(model, cost, reference)
    q = reference.copy()
    q[7] += np.radians(10.0)  # the first body joint 10 deg past its reference
    kin.update(q)
    frame = context(retargeter, q)
    error = task.compute_error(kin, frame)
    assert np.degrees(error[6]) == pytest.approx(10.0) and np.allclose(np.delete(error, 6)[6:], 0.0)
    direction = rng.normal(size=model.nv)
    numeric = directional_derivative(kin, model, q, lambda: task.compute_error(kin, frame), direction)
    jac = task.compute_jacobian(kin, frame)
    assert np.allclose((jac @ direction)[6:], numeric[6:], atol=1e-6)  # exact on the body joints


def test_the_fast_objective_equals_the_one_from_error_jacobian_and_cost(retargeter):
    kin, model = retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(1)
    q = random_q(model, rng)
    kin.update(q)
    task = PostureTask(model, np.r_[np.zeros(6), rng.uniform(0.1, 1.0, size=model.nv - 6)], pin.neutral(model))
    frame = context(retargeter, q)
    fast, slow = objectives(task, kin, frame, model.nv)
    assert np.allclose(fast[0], slow[0]) and np.allclose(fast[1], slow[1])


def test_a_step_towards_the_reference_alone_reaches_it(retargeter):
    kin, model = retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(2)
    q, reference = random_q(model, rng), random_q(model, rng)
    reference[:7] = q[:7]
    kin.update(q)
    task = PostureTask(model, np.r_[np.full(6, 1e-3), np.ones(model.nv - 6)], reference)
    hessian, linear = np.zeros((model.nv, model.nv)), np.zeros(model.nv)
    task.add_objective(hessian, linear, kin, context(retargeter, q))
    step = np.linalg.solve(hessian, -linear)
    assert np.allclose(pin.integrate(model, q, step)[7:], reference[7:], atol=1e-9)


def test_the_trajectory_posture_pulls_towards_the_frame_s_own_configuration(retargeter):
    from dataclasses import replace

    from harmon.retarget.tasks.posture import TrajectoryPostureTask

    kin, model = retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(3)
    trajectory = np.stack([random_q(model, rng) for _ in range(3)])
    task = TrajectoryPostureTask(model, np.r_[np.zeros(6), np.ones(model.nv - 6)], trajectory)
    q = trajectory[2].copy()
    q[7] += np.radians(5.0)
    kin.update(q)
    frame = replace(context(retargeter, q), t=2)
    error = task.compute_error(kin, frame)
    assert np.degrees(error[6]) == pytest.approx(5.0) and np.allclose(np.delete(error, 6)[6:], 0.0)
    fast, slow = objectives(task, kin, frame, model.nv)
    assert np.allclose(fast[0], slow[0]) and np.allclose(fast[1], slow[1])
