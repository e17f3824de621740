"""Upper-body targets: the right joints, resampled smoothly without overshoot."""

from __future__ import annotations

import numpy as np

from harmon.execute.plan import plan_execution
from harmon.execute.safety import actuated_limits, robot_limits
from harmon.execute.timeline import uniform_timeline
from harmon.execute.upper_body import resample_joints, upper_body_joints
from harmon.robots import load_robot
from tests.robot_motions import make_motion, standing_joints, wave

ROBOT = load_robot("gr1t1")


def test_upper_body_is_waist_head_arms_and_hands_without_legs():
    names = upper_body_joints(ROBOT)
    groups = ROBOT.spec.groups
    for group in ("waist", "head", "left_arm", "right_arm", "left_hand", "right_hand"):
        assert set(groups[group]) <= set(names)
    assert not set(groups["legs"]) & set(names)
    assert "L_index_intermediate_joint" in names and len(names) == 3 + 3 + 14 + 22


def test_resampled_step_does_not_overshoot():
    q = standing_joints(10)
    q[5:, ROBOT.index("right_elbow_pitch_joint")] = -1.0  # a step between frames 4 and 5
    motion = make_motion(q, fps=10.0)
    limits = actuated_limits(ROBOT, robot_limits(ROBOT))
    timeline = uniform_timeline(motion.duration, 100.0)
    out = resample_joints(motion, ROBOT, limits, timeline.motion_time)
    elbow = out[:, limits.names.index("right_elbow_pitch_joint")]
    assert elbow.min() >= -1.0 - 1e-12 and elbow.max() <= 1e-12  # stays between the two values
    assert np.all(np.diff(elbow) <= 1e-12)  # monotone through the step


def test_targets_follow_the_wave_at_the_control_rate():
    motion = wave(frequency=0.8)
    plan = plan_execution(motion, ROBOT)
    ub = plan.upper_body
    assert ub.rate == 50.0 and len(ub.times) == plan.timeline.num_ticks
    elbow = ub.targets[:, ub.joint_names.index("right_elbow_pitch_joint")]
    src_t = np.arange(motion.num_frames) / motion.fps
    expected = np.interp(plan.timeline.motion_time, src_t, motion.column("right_elbow_pitch_joint"))
    assert np.max(np.abs(np.rad2deg(elbow - expected))) < 1.0  # within a degree of the source
    left = ub.targets[:, ub.joint_names.index("left_shoulder_roll_joint")]
    assert np.allclose(left, 0.0)  # the other arm stays down
