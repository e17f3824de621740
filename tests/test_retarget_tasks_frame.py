"""The stacked frame tasks: errors in cm and degrees, Jacobians against finite differences, and the
fast objective equal to the one built from error, Jacobian and cost."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from harmon.retarget.retarget import get_retargeter
from harmon.retarget.tasks import Task
from tests.ik_cases import context, directional_derivative, random_q


@pytest.fixture(scope="module")
def retargeter(robot):
    return get_retargeter(robot)


def _at_current(retargeter, q, position_offset=0.0, turn=None):
    """A frame context whose targets are the current placements, moved by ``position_offset`` [m]
    and turned by the rotation vector ``turn`` [rad]."""
    kin, tasks = retargeter.kinematics, retargeter.frame_tasks
    kin.update(q)
    positions = kin.pos[tasks.position_rows] + position_offset
    rotations = kin.rot[tasks.orientation_rows].copy()
    if turn is not None:
        rotations = pin.exp3(turn) @ rotations
    return context(retargeter, q, positions=positions, rotations=rotations)


def test_errors_are_the_frames_distances_to_their_targets(retargeter):
    tasks, model = retargeter.frame_tasks, retargeter.model
    q = random_q(model, np.random.default_rng(0))
    turn = np.radians([0.0, 0.0, 10.0])
    frame = _at_current(retargeter, q, position_offset=np.array([0.0, 0.0, 0.05]), turn=turn)
    error = tasks.compute_error(retargeter.kinematics, frame)
    p = 3 * len(tasks.position_names)
    assert np.allclose(error[:p].reshape(-1, 3), [0.0, 0.0, -0.05])  # each frame 5 cm below its target
    assert np.allclose(np.degrees(error[p:].reshape(-1, 3)), [0.0, 0.0, -10.0])  # 10 deg short of its yaw


def test_position_jacobian_matches_finite_differences(retargeter):
    tasks, kin, model = retargeter.frame_tasks, retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(1)
    p = 3 * len(tasks.position_names)
    for _ in range(3):
        q = random_q(model, rng)
        frame = _at_current(retargeter, q, position_offset=rng.normal(scale=0.1, size=3))
        jac = tasks.compute_jacobian(kin, frame)
        direction = rng.normal(size=model.nv)
        numeric = directional_derivative(kin, model, q, lambda frame=frame: tasks.compute_error(kin, frame), direction)
        assert np.allclose(jac[:p] @ direction, numeric[:p], atol=1e-6)


def test_orientation_jacobian_is_exact_at_the_target_and_first_order_near_it(retargeter):
    tasks, kin, model = retargeter.frame_tasks, retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(2)
    p = 3 * len(tasks.position_names)
    q = random_q(model, rng)
    direction = rng.normal(size=model.nv)
    for angle_deg, tolerance in ((0.0, 1e-6), (3.0, 0.03)):
        turn = np.radians(angle_deg) * np.array([0.6, 0.0, 0.8])
        frame = _at_current(retargeter, q, turn=turn)
        jac = tasks.compute_jacobian(kin, frame)
        numeric = directional_derivative(kin, model, q, lambda frame=frame: tasks.compute_error(kin, frame), direction)
        exact = jac[p:] @ direction
        assert np.linalg.norm(exact - numeric[p:]) <= tolerance * max(np.linalg.norm(numeric[p:]), 1.0)


def test_the_fast_objective_equals_the_one_from_error_jacobian_and_cost(retargeter):
    tasks, kin, model = retargeter.frame_tasks, retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(3)
    q = random_q(model, rng)
    frame = _at_current(retargeter, q, position_offset=rng.normal(scale=0.05, size=3), turn=np.array([0.1, -0.2, 0.05]))
    fast_h, fast_c = np.zeros((model.nv, model.nv)), np.zeros(model.nv)
    tasks.add_objective(fast_h, fast_c, kin, frame)
    slow_h, slow_c = np.zeros((model.nv, model.nv)), np.zeros(model.nv)
    Task.add_objective(tasks, slow_h, slow_c, kin, frame)
    residual = tasks.compute_cost(kin, frame) * tasks.compute_error(kin, frame)
    slow_h += tasks.lm_damping * float(residual @ residual) * np.eye(model.nv)  # the damping the fast one adds
    assert np.allclose(fast_h, slow_h, atol=1e-10) and np.allclose(fast_c, slow_c, atol=1e-10)


def test_an_ankle_keeps_its_orientation_only_while_its_sole_stays_level(robot, retargeter):
    from harmon.retarget.placement import align
    from harmon.retarget.shape_fit import fit_segments
    from harmon.retarget.targets import build_targets
    from tests.edit_humans import standing_human

    human = standing_human(robot, frames=30)
    targets = align(build_targets(fit_segments(human, robot).human, robot))
    lift = np.zeros((30, 3))
    lift[10:20, 2] = 0.10  # the left ankle 10 cm up, off the floor, for a third of a second
    stance = {**targets.stance, "left": targets.stance["left"] & (lift[:, 2] == 0)}
    from dataclasses import replace

    stacked = retargeter.frame_tasks.stack(replace(targets.offset("l_ankle", lift), stance=stance))
    k = retargeter.frame_tasks.orientation_names.index("l_ankle")
    assert np.all(stacked.orientation_cost[10:20, k] == 0.0)
    assert np.all(stacked.orientation_cost[:10, k] == 0.3) and np.all(stacked.orientation_cost[20:, k] == 0.3)
