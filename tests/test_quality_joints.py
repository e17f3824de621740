"""Joint metrics: limit margins, speeds over the URDF limits, and jolts."""

from __future__ import annotations

import numpy as np

from harmon.quality.joints import joint_quality
from harmon.quality.sample import MotionSample
from tests.quality_motions import standing, with_joint


def _joints(robot, motion):
    return joint_quality(MotionSample.of(motion, robot))


def test_a_retargeted_motion_stays_inside_every_limit(robot):
    result, _ = standing()
    joints = _joints(robot, result.motion)
    assert joints.position_violations == 0 and joints.velocity_violations == 0
    assert joints.position_margin_deg > 0 and joints.velocity_ratio_max < 1.0
    assert joints.acceleration_spike_share == 0.0


def test_a_joint_past_its_limit_is_counted_with_its_margin(robot):
    result, _ = standing()
    joint = "left_elbow_pitch_joint"
    beyond = np.full(result.motion.num_frames, robot.upper[robot.index(joint)] + np.radians(2))
    joints = _joints(robot, with_joint(result.motion, robot, joint, beyond))
    assert joints.position_violations == result.motion.num_frames
    assert abs(joints.position_margin_deg + 2.0) < 1e-6


def test_too_fast_and_a_jolt_are_found(robot):
    result, _ = standing()
    joint = "right_shoulder_pitch_joint"
    vmax = robot.velocity[robot.index(joint)]
    n, fps = result.motion.num_frames, result.motion.fps
    ramp = np.clip(np.arange(n) - 20, 0, None) * 1.5 * vmax / fps  # from rest to 1.5x the limit at once
    ramp = np.clip(ramp, robot.lower[robot.index(joint)], robot.upper[robot.index(joint)])
    joints = _joints(robot, with_joint(result.motion, robot, joint, ramp))
    assert joints.velocity_violations > 0 and 1.45 < joints.velocity_ratio_max < 1.55
    assert joints.acceleration_spike_share > 0 and joints.worst_joint == joint
