"""The separation task: pairs inside the distance have the error they are inside by, its Jacobian is the
self-collision limit's row (finite differences), and a step of the task pulls the pair out."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from harmon.retarget.retarget import get_retargeter
from harmon.retarget.tasks import SeparationTask
from tests.ik_cases import ELBOW, bent_elbow, context, directional_derivative, objectives


@pytest.fixture(scope="module")
def retargeter(robot):
    return get_retargeter(robot)


def _task(retargeter, distance: float = 0.005) -> SeparationTask:
    return SeparationTask(retargeter.limit("self-collision"), distance, 10.0)


def test_a_forearm_inside_its_upper_arm_has_the_depth_as_error(retargeter):
    kin, task = retargeter.kinematics, _task(retargeter)
    q = bent_elbow(retargeter, 125.0)
    kin.update(q)
    frame = context(retargeter, q)
    _, d, *_ = task.limit.contacts(kin, frame)
    error = task.compute_error(kin, frame)
    assert len(error) >= 1 and d.min() < 0.0  # the forearm is in the upper arm
    assert error.max() == pytest.approx(0.005 - d.min())  # [m] how far inside the 5 mm it is
    kin.update(bent_elbow(retargeter, 60.0))
    assert len(task.compute_error(kin, context(retargeter, kin.q))) == 0  # apart: nothing to pull


def test_the_jacobian_matches_finite_differences(retargeter):
    kin, model, task = retargeter.kinematics, retargeter.model, _task(retargeter, 0.02)
    rng = np.random.default_rng(0)
    q = bent_elbow(retargeter, 120.0)
    kin.update(q)
    frame = context(retargeter, q)
    direction = rng.normal(size=model.nv)
    # a new context at every configuration: coal's distances, not the ones carried along the rows
    numeric = directional_derivative(
        kin, model, q, lambda: task.compute_error(kin, context(retargeter, kin.q)), direction
    )
    jac = task.compute_jacobian(kin, frame)
    assert numeric.shape == (len(jac),) and len(jac) >= 1
    assert np.allclose(jac @ direction, numeric, rtol=0.01, atol=1e-4)  # GJK converges to ~1e-6 m


def test_the_objective_is_the_one_from_error_jacobian_and_cost_and_a_step_opens_the_elbow(retargeter):
    kin, model, task = retargeter.kinematics, retargeter.model, _task(retargeter)
    q = bent_elbow(retargeter, 125.0)
    kin.update(q)
    frame = context(retargeter, q)
    fast, slow = objectives(task, kin, frame, model.nv)
    assert np.allclose(fast[0], slow[0]) and np.allclose(fast[1], slow[1])
    hessian = fast[0] + 1e-4 * np.eye(model.nv)  # a little damping, as the IK's
    step = np.linalg.solve(hessian, -fast[1])
    elbow = model.joints[model.getJointId(ELBOW)].idx_v
    assert step[elbow] < 0.0  # the elbow opens
    kin.update(pin.integrate(model, q, step))
    after = task.limit.contacts(kin, context(retargeter, kin.q))[1]
    assert after.min() > -0.001  # out of the upper arm, to within a millimetre
