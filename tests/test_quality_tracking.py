"""Tracking metrics: a retargeted human is followed closely; a robot arm that does not follow is seen."""

from __future__ import annotations

import numpy as np

from harmon.quality.sample import MotionSample
from harmon.quality.tracking import LIMBS, limb_angles, tracking_quality
from harmon.skeleton import INDEX
from harmon.types import HumanMotion
from tests.quality_motions import shifted, standing


def test_a_retargeted_standing_human_is_followed_within_2cm_and_3_degrees(robot):
    result, human = standing()
    exact = tracking_quality(MotionSample.of(result.motion, robot, human), result.targets)
    rebuilt = tracking_quality(MotionSample.of(result.motion, robot, human))
    for t in (exact, rebuilt):
        assert t.keypoint_mean_cm < 2.0 and t.local_mean_cm < 2.0
        assert t.limb_angle_mean_deg < 3.0


def test_the_human_raising_an_arm_the_robot_keeps_down_shows_on_that_arm(robot):
    result, human = standing()
    joints = human.joints.copy()
    sh = joints[:, INDEX["r_shoulder"]]
    joints[:, INDEX["r_elbow"]] = sh + [0.0, -0.25, 0.0]  # arm straight out to the side
    joints[:, INDEX["r_wrist"]] = sh + [0.0, -0.49, 0.0]
    angles = limb_angles(MotionSample.of(result.motion, robot, HumanMotion(joints, fps=human.fps)))
    upper = angles[:, LIMBS.index(("r_shoulder", "r_elbow"))]
    assert np.all(np.abs(upper - 70.0) < 10.0)  # from 20 degrees out to level
    assert np.all(angles[:, LIMBS.index(("l_shoulder", "l_elbow"))] < 5.0)


def test_global_error_sees_a_displaced_robot_and_the_local_one_does_not(robot):
    result, human = standing()
    moved = shifted(result.motion, offset=(0.2, 0.0, 0.0))
    t = tracking_quality(MotionSample.of(moved, robot, human), result.targets)
    assert 18.0 < t.keypoint_mean_cm < 22.0
    assert t.local_mean_cm < 2.0


def test_no_human_no_tracking(robot):
    result, _ = standing()
    assert tracking_quality(MotionSample.of(result.motion, robot)) is None
