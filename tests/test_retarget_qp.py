"""The step's QP: DAQP built in, any installed qpsolvers backend by name, unknown names refused with
the valid ones, and the limit that makes a QP infeasible found."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import UnknownNameError
from harmon.retarget import IkConfig
from harmon.retarget.qp import QpError, QpProblem, available_solvers, infeasible_limits, solve_qp


def _problem(rows=None, bound=None, owners=()) -> QpProblem:
    """min 1/2 |x - (1, -2, 0.5)|^2 with -1 <= x1 <= 1, x2 <= 0.1 (x0 unbounded)."""
    n = 3
    rows = np.zeros((0, n)) if rows is None else np.asarray(rows, dtype=float)
    bound = np.zeros(0) if bound is None else np.asarray(bound, dtype=float)
    return QpProblem(
        np.eye(n),
        -np.array([1.0, -2.0, 0.5]),
        np.array([-np.inf, -1.0, -np.inf]),
        np.array([np.inf, 1.0, 0.1]),
        rows,
        bound,
        owners,
    )


def test_daqp_solves_bounds_and_rows():
    assert np.allclose(solve_qp(_problem()), [1.0, -1.0, 0.1])
    x = solve_qp(_problem([[1.0, 1.0, 1.0]], [-0.5], (("sum", 1),)))
    assert np.allclose(x, [0.5, -1.0, 0.0])  # KKT: x = a - 0.5 (1, 1, 1), x1 held at its bound


def test_an_infeasible_qp_names_the_limit_that_cannot_be_met():
    problem = _problem([[1.0, 1.0, 1.0], [0.0, 1.0, 0.0]], [0.5, -2.0], (("sum", 1), ("x1 below -2", 1)))
    with pytest.raises(QpError, match="infeasible") as info:
        solve_qp(problem)
    assert info.value.flag == -1
    assert infeasible_limits(problem) == ("x1 below -2",)  # it contradicts the bound x1 >= -1 alone


def test_every_available_backend_gives_daqps_answer():
    problem = _problem([[1.0, 1.0, 1.0]], [-0.5], (("sum", 1),))
    reference = solve_qp(problem)
    for name in available_solvers():
        assert np.allclose(solve_qp(problem, name), reference, atol=1e-5), name


def test_an_unknown_solver_is_refused_with_the_ones_available():
    with pytest.raises(UnknownNameError) as info:
        IkConfig(solver="gurobi-not-here")
    assert "daqp" in info.value.valid and "valid: " in str(info.value)


def test_the_retargeter_solves_with_the_configured_backend(robot):
    """A short arm raise with another backend (clarabel, an interior-point method) ends where DAQP's does."""
    others = [s for s in available_solvers() if s != "daqp"]
    if not others:
        pytest.skip("no QP backend besides daqp is installed (pip install 'harmon[qp]' clarabel)")
    from harmon.retarget import retarget
    from tests.edit_humans import arm_raise_human

    human = arm_raise_human(robot, side="r", peak_deg=120.0, frames=30)
    daqp = retarget(human, robot)
    other = retarget(human, robot, config=IkConfig(solver=others[0]))
    assert other.report["ik_config"]["solver"] == others[0]
    hand = robot.spec.keypoints["right_hand"]
    a, _ = robot.motion_frames(daqp.motion, [hand])
    b, _ = robot.motion_frames(other.motion, [hand])
    # [m] the hand within 1 cm: the acceleration limit bounds each step around the last one, so the
    # backends' differences at the 1e-6 level carry on from frame to frame (7 mm at most here)
    assert np.max(np.linalg.norm(a - b, axis=-1)) < 0.01
