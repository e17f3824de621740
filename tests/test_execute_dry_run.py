"""The dry-run backend: a context manager that checks and logs the stream instead of sending it."""

from __future__ import annotations

import json

import numpy as np
import pytest

from harmon.errors import UnknownNameError
from harmon.execute.adapters import DeviceNotConnectedError, make_adapter, stream_plan
from harmon.execute.plan import plan_execution
from harmon.robots import load_robot
from tests.robot_motions import straight_walk, wave

ROBOT = load_robot("gr1t1")


@pytest.fixture(scope="module")
def plan():
    return plan_execution(straight_walk(0.6, seconds=2.0), ROBOT)


def test_streaming_a_plan_logs_every_tick_with_no_problems(plan, tmp_path):
    with make_adapter("dry-run", plan, ROBOT, log_dir=tmp_path) as robot:
        stats = stream_plan(robot, plan)
    assert stats.ticks == plan.timeline.num_ticks
    summary = robot.summary()
    assert summary["problems"] == 0 and summary["stopped"] and not robot.is_connected
    lines = [json.loads(x) for x in (tmp_path / "dry_run.jsonl").read_text().splitlines()]
    ticks = [x for x in lines if "upper_body" in x]
    assert len(ticks) == stats.ticks and len(ticks[0]["upper_body"]) == len(plan.upper_body.joint_names)
    assert lines[-2] == {"stop": True, "locomotion": [0.0, 0.0, 0.0]} and "summary" in lines[-1]
    assert max(t["locomotion"][0] for t in ticks) > 0.4  # it walked forward


def test_dry_run_flags_targets_outside_the_limits_and_bad_timing(plan, tmp_path):
    robot = make_adapter("dry-run", plan, ROBOT, log_dir=tmp_path)
    names = robot.joint_names
    home = np.zeros(len(names))
    with robot:
        robot.send_upper_body(0.0, home)
        robot.send_locomotion(0.0, 0.0, 0.0, 0.0)
        jump = home.copy()
        jump[names.index("right_elbow_pitch_joint")] = 0.5  # 25 rad/s in one 20 ms tick
        robot.send_upper_body(0.02, jump)
        robot.send_locomotion(0.02, 2.0, 0.0, 0.0)  # faster than 1 m/s
        beyond = jump.copy()
        beyond[names.index("head_yaw_joint")] = 3.0  # beyond 2.71 rad
        robot.send_upper_body(0.05, beyond)  # 30 ms after the previous one
    problems = " | ".join(robot.problems)
    assert "right_elbow_pitch_joint moves at 25.000 rad/s" in problems
    assert "head_yaw_joint at 3.0000 rad outside" in problems
    assert "walking command (2.000" in problems and "30.000 ms after the previous one" in problems


def test_sending_before_connect_says_what_to_do(plan):
    robot = make_adapter("dry-run", plan, ROBOT)
    with pytest.raises(DeviceNotConnectedError, match="connect"):
        robot.send_locomotion(0.0, 0.0, 0.0, 0.0)


def test_unknown_backend_lists_the_valid_ones(plan):
    with pytest.raises(UnknownNameError, match="dry-run"):
        make_adapter("ros", plan, ROBOT)


def test_stop_runs_when_the_stream_fails(tmp_path):
    plan = plan_execution(wave(seconds=1.0), ROBOT)
    robot = make_adapter("dry-run", plan, ROBOT, log_dir=tmp_path)
    with pytest.raises(RuntimeError), robot:
        robot.send_upper_body(0.0, np.zeros(len(robot.joint_names)))
        raise RuntimeError("operator abort")
    assert robot.stopped and not robot.is_connected


def test_realtime_stream_keeps_the_control_period(tmp_path):
    plan = plan_execution(wave(seconds=0.5), ROBOT)
    with make_adapter("dry-run", plan, ROBOT, log_dir=tmp_path) as robot:
        stats = stream_plan(robot, plan, realtime=True)
    assert stats.realtime and stats.seconds >= plan.timeline.duration - 0.01
    assert robot.summary()["problems"] == 0  # (lateness depends on the machine's load: reported, not asserted)
