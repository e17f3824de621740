"""The solver iterates its list of limits: one more limit is one more class appended to the list, and
a QP with no solution fails with the frame, the mode and the limit that made it infeasible."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.retarget.ik import Retargeter
from harmon.retarget.limits import Limit
from harmon.retarget.placement import align
from harmon.retarget.shape_fit import fit_segments
from harmon.retarget.solution import IkFailure
from harmon.retarget.targets import build_targets
from tests.edit_humans import arm_raise_human


class WristCeiling(Limit):
    """Keeps a frame below a height: ``g = z - height``, one row."""

    name = "wrist ceiling"

    def __init__(self, kinematics, frame: str, height: float, gain: float = 0.5) -> None:
        self.row = kinematics.index(frame)
        self.height = height  # [m]
        self.gain = gain

    def values(self, kinematics, frame):
        return np.array([kinematics.pos[self.row, 2] - self.height])

    def compute_qp_inequalities(self, kinematics, frame):
        linear, _ = kinematics.jacobians()
        return linear[self.row, 2:3], -self.gain * self.values(kinematics, frame)


class Impossible(Limit):
    """``dq_x <= -1`` and ``dq_x >= 1`` at once: no step satisfies it."""

    name = "impossible"

    def values(self, kinematics, frame):
        return np.array([1.0, 1.0])

    def compute_qp_inequalities(self, kinematics, frame):
        rows = np.zeros((2, kinematics.model.nv))
        rows[0, 0], rows[1, 0] = 1.0, -1.0
        return rows, np.array([-1.0, -1.0])


@pytest.fixture(scope="module")
def arm_targets(robot):
    human = arm_raise_human(robot, side="r", peak_deg=150.0, frames=90)
    return align(build_targets(fit_segments(human, robot).human, robot))


def _wrist_height(solution, robot) -> np.ndarray:
    return solution.positions[:, solution.frames.index(robot.spec.retarget_frames["r_wrist"]), 2]


def test_an_appended_limit_is_obeyed_on_every_frame(robot, arm_targets):
    retargeter = Retargeter(robot)
    free = _wrist_height(retargeter.solve(arm_targets), robot)
    ceiling = float(arm_targets.positions["r_shoulder"][0, 2])  # [m] the hand may not rise above the shoulder
    assert free.max() > ceiling + 0.2  # the raised hand goes 20 cm and more above it
    retargeter.limits = (
        *retargeter.limits,
        WristCeiling(retargeter.kinematics, robot.spec.retarget_frames["r_wrist"], ceiling),
    )
    held = _wrist_height(retargeter.solve(arm_targets), robot)
    assert held.max() < ceiling + 0.002, f"the wrist rose {100 * (held.max() - ceiling):.1f} cm above its ceiling"
    assert held.max() > ceiling - 0.02  # and it still goes as high as it may


def test_an_infeasible_limit_fails_with_the_frame_mode_limit_and_qp(robot, arm_targets):
    retargeter = Retargeter(robot)
    retargeter.limits = (*retargeter.limits, Impossible())
    with pytest.raises(IkFailure) as info:
        retargeter.solve(arm_targets)
    failure = info.value
    assert failure.frame == 0 and failure.mode == "solve, warm-up"
    assert failure.infeasible == ("impossible",)
    assert failure.error.flag == -1  # DAQP: infeasible
    owners = dict(failure.problem.owners)
    assert owners["floor"] == 8 and owners["impossible"] == 2
    assert failure.problem.rows.shape == (sum(owners.values()), retargeter.model.nv)
    message = str(failure)
    assert "\n" not in message
    assert message.startswith("IK failed at frame 0 (solve, warm-up): daqp exit flag -1 (infeasible)")
    assert "infeasible with the impossible limit" in message and "rows: floor 8, " in message


def test_a_limit_the_upper_body_cannot_change_is_left_out_of_an_upper_body_solve(robot, arm_targets):
    retargeter = Retargeter(robot)
    hold = retargeter.solve(arm_targets).q
    retargeter.limits = (*retargeter.limits, Impossible())  # acts on the floating base only
    solution = retargeter.solve_upper_body(arm_targets.offset("l_wrist", np.tile([0.05, 0.0, 0.05], (90, 1))), hold)
    assert np.array_equal(solution.q[:, :7], hold[:, :7])


def test_only_solver_failures_become_ik_failures(robot, arm_targets, monkeypatch):
    import harmon.retarget.sweep as sweep

    def broken(*args, **kwargs):
        raise ValueError("a bug, not a solver failure")

    monkeypatch.setattr(sweep, "solve_qp", broken)
    with pytest.raises(ValueError):
        Retargeter(robot).solve(arm_targets)
