"""The damping task: it weighs each coordinate's step and pulls nowhere."""

from __future__ import annotations

import numpy as np

from harmon.retarget.retarget import get_retargeter
from harmon.retarget.tasks import DampingTask, Task
from tests.ik_cases import context, random_q


def test_damping_adds_the_squared_costs_to_the_diagonal_and_nothing_to_the_linear_term(robot):
    retargeter = get_retargeter(robot)
    kin, model = retargeter.kinematics, retargeter.model
    q = random_q(model, np.random.default_rng(0))
    kin.update(q)
    cost = np.linspace(0.0, 0.1, model.nv)
    task = DampingTask(cost)
    frame = context(retargeter, q)
    hessian, linear = np.zeros((model.nv, model.nv)), np.zeros(model.nv)
    task.add_objective(hessian, linear, kin, frame)
    assert np.allclose(hessian, np.diag(cost**2)) and not linear.any()
    slow = np.zeros((model.nv, model.nv)), np.zeros(model.nv)
    Task.add_objective(task, *slow, kin, frame)
    assert np.allclose(slow[0], hessian) and not slow[1].any()


def test_the_retargeter_damps_every_body_joint_by_the_configured_step_cost(robot):
    retargeter = get_retargeter(robot)
    damping = next(t for t in retargeter.tasks if isinstance(t, DampingTask))
    assert np.allclose(damping.weight[6:], retargeter.config.step_cost**2 + retargeter.config.damping)
    assert np.allclose(damping.weight[:6], retargeter.config.damping)  # the floating base: Tikhonov only
