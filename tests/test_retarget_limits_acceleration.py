"""The acceleration limit: a body joint's speed changes by at most 0.45 of its URDF velocity limit
from one frame to the next, so a retargeted arm no longer jolts where the wrist's task leaves a
joint free (the shoulder yaw of a nearly straight arm), and the arm still follows the human."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pinocchio as pin
import pytest

from harmon.quality import assess
from harmon.retarget.config import IkConfig
from harmon.retarget.retarget import get_retargeter
from harmon.thresholds import threshold
from tests.ik_cases import DT, context, random_q

SPIKE = 0.5  # the check's jolt: a change of speed over half the velocity limit in one frame


@pytest.fixture(scope="module")
def retargeter(robot):
    return get_retargeter(robot)


def test_a_joint_keeps_its_speed_and_may_not_stop_dead(retargeter):
    limit, kin, model = retargeter.limit("acceleration"), retargeter.kinematics, retargeter.model
    q = random_q(model, np.random.default_rng(7))
    speed = model.velocityLimit[limit.indices]  # [rad/s]
    step = np.zeros(model.nv)
    step[limit.indices] = 0.8 * speed * DT  # the step into this frame: 0.8 of the velocity limit
    kin.update(q)
    frame = replace(context(retargeter, q), velocity=step)
    lower, upper = limit.bounds(kin, frame)
    budget = 0.45 * speed * DT
    assert np.allclose(lower, step[limit.indices] - budget) and np.allclose(upper, step[limit.indices] + budget)
    assert np.all(lower > 0.0)  # stopping (a step of zero) is out of reach: a jolt of 0.8 of the limit
    kin.update(pin.integrate(model, q, step))
    assert np.all(limit.values(kin, frame) <= 0.0)  # the same speed again is within the limit


def test_the_first_frame_of_a_chain_is_free(retargeter):
    limit, kin, model = retargeter.limit("acceleration"), retargeter.kinematics, retargeter.model
    q = random_q(model, np.random.default_rng(8))
    kin.update(q)
    lower, upper = limit.bounds(kin, context(retargeter, q))
    assert np.all(np.isinf(lower)) and np.all(np.isinf(upper))


@pytest.fixture(scope="module")
def steps_sideways(robot):
    from harmon.motion.generators import get_generator

    generated = get_generator("composer").generate("a person steps sideways to the left", seed=0)
    return generated.human


def _jolts(robot, motion) -> np.ndarray:
    """(T - 2,) bool: frames where some joint's speed changes by more than half its velocity limit."""
    q = robot.reorder(motion)
    change = np.abs(np.diff(q, n=2, axis=0)) * motion.fps / robot.velocity
    return np.any(change > SPIKE, axis=1)


def test_a_sideways_step_no_longer_jolts_the_left_shoulder(robot, steps_sideways):
    """Without the limit the left shoulder yaw jolts on 11 of 101 frames; with it on none, and the arms
    follow the human as closely (keypoint error within 0.2 cm, limb directions within 0.5 degrees)."""
    from harmon.retarget import retarget

    free = retarget(steps_sideways, robot, config=IkConfig(speed_change=None))
    limited = retarget(steps_sideways, robot)
    assert _jolts(robot, free.motion).sum() >= 5
    assert _jolts(robot, limited.motion).sum() == 0
    before = assess(free.motion, steps_sideways, robot=robot).metrics
    after = assess(limited.motion, steps_sideways, robot=robot).metrics
    assert after["joints"]["acceleration_spike_share"] <= threshold("joints.acceleration_spike_share").value
    for group in ("left_arm", "right_arm"):
        grown = _arm_cm(limited, group) - _arm_cm(free, group)
        assert grown < 0.2, (group, grown)
    assert after["tracking"]["limb_angle_mean_deg"] < before["tracking"]["limb_angle_mean_deg"] + 0.5


def _arm_cm(result, group: str) -> float:
    return float(result.report["keypoint_error"]["groups"][group]["mean_cm"])


def test_the_legs_follow_the_human_steps_unlimited(robot, retargeter):
    """Held to the limit, a foot that stops dead at its plant slides instead (GR3 walks: sliding over
    the check on 4 of the dev prompts); the limit holds the waist, head and arms."""
    limit, model = retargeter.limit("acceleration"), retargeter.model
    limited = {model.names[j] for j in range(2, model.njoints) if model.joints[j].idx_v in set(limit.indices)}
    assert limited == {j for g in ("waist", "head", "left_arm", "right_arm") for j in robot.spec.groups[g]}
