"""Walking commands: integrating them retraces the pelvis path; limits, segments, time-scaling."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.execute.locomotion import (
    LocomotionLimits,
    floor_path,
    integrate_commands,
    plan_locomotion,
    required_slowdown,
)
from harmon.execute.timeline import build_timeline, uniform_timeline
from tests.robot_motions import circle_walk, side_step, straight_walk, turn_in_place, wave


def _plan(motion, rate=50.0):
    timeline = build_timeline(motion.duration, rate, required_slowdown(motion))
    return plan_locomotion(motion, timeline), timeline


def _within_limits(commands: np.ndarray, lim: LocomotionLimits) -> bool:
    eps = 1e-9
    return bool(
        np.all(commands[:, 0] <= lim.vx_forward + eps)
        and np.all(commands[:, 0] >= -lim.vx_backward - eps)
        and np.all(np.abs(commands[:, 1]) <= lim.vy + eps)
        and np.all(np.abs(commands[:, 2]) <= lim.yaw_rate + eps)
    )


@pytest.mark.parametrize(
    "motion",
    [straight_walk(0.8), straight_walk(-0.4), turn_in_place(np.pi), circle_walk(), side_step(0.4)],
    ids=["forward", "backward", "turn-around", "circle", "side-step"],
)
def test_integrated_commands_retrace_the_pelvis_within_10cm_and_10deg(motion):
    plan, _ = _plan(motion)
    pos, yaw = plan.path_error()
    assert pos < 0.10 and yaw < 10.0
    assert _within_limits(plan.commands, plan.limits)
    end = plan.integrate()[-1]
    final = floor_path(motion)[-1]
    assert np.hypot(*(end[:2] - final[:2])) < 0.05  # the robot ends where the motion ends


def test_forward_walk_commands_forward_speed_in_the_body_frame():
    plan, _ = _plan(straight_walk(0.8))
    walking = plan.commands[plan.walking]
    assert np.median(walking[:, 0]) == pytest.approx(0.8, abs=0.1)
    assert np.max(np.abs(walking[:, 1])) < 0.2  # gait sway is smoothed out, not walked sideways


def test_turning_robot_walks_forward_in_its_own_frame():
    plan, _ = _plan(circle_walk(radius=1.0, speed=0.7))
    walking = plan.commands[plan.walking]
    assert np.median(walking[:, 0]) > 0.5  # forward in the body frame all around the circle
    assert np.median(walking[:, 2]) == pytest.approx(0.7, abs=0.15)  # yaw rate = v / r, counter-clockwise


def test_too_fast_walk_is_slowed_down_not_shortened():
    motion = straight_walk(1.6, seconds=4.0)  # faster than the 1.0 m/s forward limit
    plan, timeline = _plan(motion)
    assert timeline.stretched and timeline.duration > motion.duration * 1.3
    assert _within_limits(plan.commands, plan.limits)
    assert plan.path_error()[0] < 0.10
    covered = plan.integrate()[-1, 0]
    assert covered == pytest.approx(floor_path(motion)[-1, 0], abs=0.05)


def test_without_slowdown_a_too_fast_walk_falls_behind():
    motion = straight_walk(1.6, seconds=4.0)
    plan = plan_locomotion(motion, uniform_timeline(motion.duration, 50.0))
    assert plan.path_error()[0] > 0.3  # the limits hold; distance would be lost without time-scaling


def test_standing_motion_is_one_stand_segment_with_zero_commands():
    plan, _ = _plan(wave())
    assert [s.mode for s in plan.segments] == ["stand"]
    assert np.all(plan.commands == 0.0)


def test_side_step_is_stand_walk_stand_with_hysteresis():
    plan, _ = _plan(side_step(0.4, seconds=4.0))
    assert [s.mode for s in plan.segments] == ["stand", "walk", "stand"]
    walking = plan.commands[plan.walking]
    assert np.max(walking[:, 1]) > 0.1 and np.max(np.abs(walking[:, 0])) < 0.05  # to the left, not forward


def test_integration_of_a_constant_turn_traces_a_circle():
    rate, n = 50.0, 315  # 2 pi / (0.5 rad/s) = 12.57 s at 50 Hz is 628 ticks; half a circle here
    commands = np.tile([0.5, 0.0, 0.5], (n, 1))
    poses = integrate_commands(commands, rate, np.zeros(3))
    radius = np.linalg.norm(poses[:, :2] - [0.0, 1.0], axis=1)  # centre at (0, v / w) to the left
    assert np.allclose(radius, 1.0, atol=1e-3)
