"""The safety envelope: whatever comes in, the exported targets stay inside every limit."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from harmon.execute.plan import PlanConfig, plan_execution
from harmon.execute.safety import JointLimits, actuated_limits, check_envelope, limit_trajectory, robot_limits
from harmon.robots import load_robot
from tests.robot_motions import make_motion, standing_joints, wave

ROBOT = load_robot("gr1t1")
LIMITS = robot_limits(ROBOT)


def _assert_inside(plan) -> None:
    joints = plan.joints.targets
    assert check_envelope(joints, plan.rate, LIMITS) == []
    assert plan.exported_violations == ()
    assert np.allclose(ROBOT.apply_mimic(joints), joints)  # mimic joints follow their sources


@st.composite
def random_motions(draw):
    """Random joint trajectories: smooth ones, noise across (and beyond) the range, jumps."""
    seed = draw(st.integers(0, 2**31 - 1))
    frames = draw(st.integers(2, 40))
    fps = draw(st.sampled_from([10.0, 20.0, 30.0, 60.0]))
    kind = draw(st.sampled_from(["noise", "smooth", "jumps", "huge"]))
    rng = np.random.default_rng(seed)
    lo, hi = ROBOT.lower, ROBOT.upper
    if kind == "noise":
        q = rng.uniform(lo - 1.0, hi + 1.0, size=(frames, len(lo)))
    elif kind == "smooth":
        t = np.arange(frames)[:, None] / fps
        q = (lo + hi) / 2 + (hi - lo) * 0.8 * np.sin(
            2 * np.pi * rng.uniform(0.1, 4.0, len(lo)) * t + rng.uniform(0, 6, len(lo))
        )
    elif kind == "jumps":
        q = np.repeat(rng.choice([-1.0, 1.0], size=(max(frames // 5, 1), len(lo))) * 5.0, 5, axis=0)[:frames]
        q = np.vstack([q, np.repeat(q[-1:], frames - len(q), axis=0)]) if len(q) < frames else q
    else:
        q = rng.normal(0.0, 50.0, size=(frames, len(lo)))
    q = q.copy()
    q[:, ROBOT.indices([r.joint for r in ROBOT.mimic])] = rng.uniform(
        -3, 3, size=(frames, len(ROBOT.mimic))
    )  # broken mimic too
    xy = np.cumsum(rng.normal(0, 0.05, size=(frames, 2)), axis=0)
    yaw = np.cumsum(rng.normal(0, 0.1, size=frames))
    return make_motion(q, xy, yaw, fps)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_motions(), st.sampled_from([20.0, 50.0, 100.0]))
def test_exported_targets_are_always_inside_position_velocity_and_acceleration_limits(motion, rate):
    plan = plan_execution(motion, ROBOT, PlanConfig(rate=rate))
    _assert_inside(plan)
    lim = plan.locomotion.limits
    cmd = plan.locomotion.commands
    assert np.all(cmd[:, 0] <= lim.vx_forward + 1e-9) and np.all(cmd[:, 0] >= -lim.vx_backward - 1e-9)
    assert np.all(np.abs(cmd[:, 1]) <= lim.vy + 1e-9) and np.all(np.abs(cmd[:, 2]) <= lim.yaw_rate + 1e-9)


def test_out_of_limit_source_is_reported_and_repaired():
    q = standing_joints(60)
    q[:, ROBOT.index("left_shoulder_pitch_joint")] = -4.0  # beyond -2.79
    q[30:, ROBOT.index("R_index_proximal_joint")] = -1.5  # a finger snapping shut in one frame
    plan = plan_execution(make_motion(q), ROBOT)
    found = {(v.joint, v.kind) for v in plan.input_violations}
    assert ("left_shoulder_pitch_joint", "position") in found
    assert ("R_index_proximal_joint", "velocity") in found
    repaired = {r["joint"] for r in plan.repairs}
    assert "R_index_proximal_joint" in repaired
    _assert_inside(plan)
    shoulder = plan.joints.targets[:, ROBOT.index("left_shoulder_pitch_joint")]
    assert np.allclose(shoulder[5:], ROBOT.lower[ROBOT.index("left_shoulder_pitch_joint")])  # held at the limit


def test_feasible_motion_passes_unchanged():
    plan = plan_execution(wave(frequency=0.5), ROBOT)
    assert plan.input_violations == () and plan.repairs == () and not plan.timeline.stretched
    _assert_inside(plan)


def test_fast_arm_slows_the_clock_instead_of_losing_amplitude():
    motion = wave(frequency=2.5)  # the elbow swings faster than its 7.33 rad/s limit
    plan = plan_execution(motion, ROBOT)
    assert plan.timeline.stretched and plan.timeline.duration > motion.duration
    elbow = plan.joints.targets[:, ROBOT.index("right_elbow_pitch_joint")]
    source = motion.column("right_elbow_pitch_joint")
    assert np.ptp(elbow[len(elbow) // 3 :]) > 0.9 * np.ptp(source[len(source) // 3 :])  # swing kept
    _assert_inside(plan)


def test_limiter_approaches_a_jump_without_overshoot():
    lim = JointLimits(("j",), np.array([-2.0]), np.array([2.0]), np.array([3.0]), np.array([20.0]))
    target = np.zeros((200, 1))
    target[20:] = 1.0
    out = limit_trajectory(target, 50.0, lim)
    assert out.max() <= 1.0 + 1e-9 and out[-1, 0] == pytest.approx(1.0, abs=1e-6)
    assert check_envelope(out, 50.0, lim) == []


def test_mimic_joints_tighten_their_source_limits():
    act = actuated_limits(ROBOT, LIMITS)
    thumb = act.names.index("L_thumb_proximal_pitch_joint")  # its distal joint moves 1.06x as fast
    assert act.velocity[thumb] == pytest.approx(LIMITS.velocity[ROBOT.index("L_thumb_distal_joint")] / 1.06)
