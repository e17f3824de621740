"""Wrist commands become displacements in the robot's own frame; offsets become smooth curves."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.agents import observe
from harmon.agents.commands import parse_commands
from harmon.agents.schemas import AdjustEntry, Movement
from harmon.edit.primitives import chain_offset, sampled_offsets
from harmon.edit.timeline import offset_curve
from harmon.types import RobotMotion


def _turned_motion(robot, yaw_deg: float, n: int = 31, right_shoulder: np.ndarray | None = None) -> RobotMotion:
    half = np.radians(yaw_deg) / 2
    q = np.zeros((n, len(robot.joint_names)))
    if right_shoulder is not None:
        q[:, robot.index("right_shoulder_roll_joint")] = right_shoulder
    return RobotMotion(
        "gr1t1",
        30.0,
        robot.joint_names,
        q,
        np.tile([0.3, -0.2, 0.9], (n, 1)),
        np.tile([np.cos(half), 0, 0, np.sin(half)], (n, 1)),
    )


def test_directions_follow_the_robots_heading(robot):
    obs = observe(_turned_motion(robot, 90.0), robot)  # facing world +y: its left is world -x
    step = lambda text: chain_offset(parse_commands(text), "right", obs, 1)  # noqa: E731
    assert np.allclose(step("move_left"), [-0.20, 0, 0], atol=1e-9)
    assert np.allclose(step("move_forward"), [0, 0.10, 0], atol=1e-9)
    assert np.allclose(step("move_up;move_right;move_backward"), [0.20, -0.10, 0.20], atol=1e-9)
    assert np.allclose(step("no_change"), 0.0)


def test_toward_moves_go_15cm_along_the_line_and_stop_short(robot):
    obs = observe(_turned_motion(robot, 0.0), robot)
    hand, head = obs.world["right_hand"][1], obs.world["head"][1]
    move = chain_offset(parse_commands("move_toward_head"), "right", obs, 1)
    assert np.linalg.norm(move) == pytest.approx(0.15)
    assert np.allclose(move / 0.15, (head - hand) / np.linalg.norm(head - hand))
    many = chain_offset(parse_commands(";".join(["move_toward_hip"] * 8)), "right", obs, 1)
    assert np.linalg.norm(hand + many - obs.world["right_hip"][1]) == pytest.approx(0.05, abs=1e-6)


def test_offsets_are_zero_before_the_hand_moves_and_after_it_returns(robot):
    n = 91
    t = np.arange(n)
    lift = np.where((t >= 20) & (t <= 70), np.sin(np.pi * (t - 20) / 50), 0.0) * 1.2  # [rad]
    obs = observe(_turned_motion(robot, 0.0, n, right_shoulder=-lift), robot)
    start, end = obs.active_window("right")
    assert 20 < start < 35 and 55 < end < 70
    ramp_start = obs.sampled[1] - 12  # 20 cm ramps in over 0.4 s, even where the hand starts later
    entries = [
        AdjustEntry(frame=i, movement=Movement(right_wrist="move_up" if i in (1, 2) else "no_change")) for i in range(4)
    ]
    at = sampled_offsets(entries, obs, "fixed")
    assert np.allclose(at["right"][:, 2], [0, 0.2, 0.2, 0]) and np.allclose(at["left"], 0)
    curve = offset_curve("right", at["right"], obs)
    assert np.allclose(curve[: min(start, ramp_start) + 1], 0) and np.allclose(
        curve[max(end, obs.sampled[2] + 12) :], 0
    )
    assert np.all(curve[: ramp_start - 1] == 0) and np.all(curve[obs.sampled[2] + 13 :] == 0)
    assert np.allclose(curve[obs.sampled[1:3], 2], 0.2)
    assert np.all(curve[:, 2] <= 0.2 + 1e-12) and np.all(curve[:, 2] >= -1e-12)  # never beyond the command
    assert np.max(np.abs(np.diff(curve[:, 2], 2))) < 0.01  # smooth: no kinks


def test_a_hand_that_never_moves_is_edited_between_the_first_and_last_frame(robot):
    obs = observe(_turned_motion(robot, 0.0, 61), robot)
    assert obs.active_window("left") is None
    at = np.array([[0, 0, 0], [0.1, 0, 0], [0.1, 0, 0], [0, 0, 0]])
    curve = offset_curve("left", at, obs)
    assert curve[0, 0] == 0 and abs(curve[-1, 0]) < 1e-12 and curve[20, 0] == pytest.approx(0.1)
