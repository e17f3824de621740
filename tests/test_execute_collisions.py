"""The self-collision report of a motion: an arm through the torso and hands through each other are
found, by pair and in time."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.execute.collisions import check_self_collisions
from harmon.robots import load_robot
from tests.robot_motions import make_motion, smoothstep, standing_joints, wave

ROBOT = load_robot("gr1t1")


def test_standing_and_waving_are_free_of_self_collision():
    report = check_self_collisions(wave(seconds=1.5), ROBOT)
    assert report.frames_in_collision == 0 and report.pairs == ()
    assert report.excluded["same_hand"] > 0 and report.excluded["adjacent"] > 0


def test_arm_swung_through_the_torso_is_reported_by_pair_and_time():
    fps = 20.0
    t = np.arange(40) / fps
    q = standing_joints(len(t))
    # the right upper arm swings forward and across the chest from t = 1 s on
    q[:, ROBOT.index("right_shoulder_pitch_joint")] = -1.4 * smoothstep(t, 0.0, 0.8)
    q[:, ROBOT.index("right_shoulder_yaw_joint")] = 1.6 * smoothstep(t, 1.0, 1.5)
    q[:, ROBOT.index("right_shoulder_roll_joint")] = 0.57 * smoothstep(t, 1.0, 1.5)
    q[:, ROBOT.index("right_elbow_pitch_joint")] = -1.8 * smoothstep(t, 1.0, 1.5)
    report = check_self_collisions(make_motion(q, fps=fps), ROBOT)
    torso = [p for p in report.pairs if p.parts == "right_arm/torso"]
    assert torso and torso[0].first == "torso_link" and torso[0].max_depth > 0.02, [p.parts for p in report.pairs]
    start, end = torso[0].ranges[0]
    assert 1.0 < start < 1.6 and end == pytest.approx(t[-1])  # from partway into the swing to the end
    assert not any(p.parts.startswith("left_arm/left") for p in report.pairs)  # the left arm stayed out of it
    assert report.frames_in_collision > 0 and report.summary()["frames_by_parts"]


def test_hands_pushed_through_each_other_are_a_hand_hand_collision():
    fps = 20.0
    t = np.arange(30) / fps
    q = standing_joints(len(t))
    reach = smoothstep(t, 0.0, 1.0)
    for side, sign in (("left", 1.0), ("right", -1.0)):
        q[:, ROBOT.index(f"{side}_shoulder_pitch_joint")] = -1.3 * reach  # arms forward
        q[:, ROBOT.index(f"{side}_shoulder_yaw_joint")] = -sign * 0.9 * reach  # forearms inward, crossing
        q[:, ROBOT.index(f"{side}_elbow_pitch_joint")] = -0.9 * reach
    report = check_self_collisions(make_motion(q, fps=fps), ROBOT)
    hand_pairs = [p for p in report.pairs if p.parts == "left_hand/right_hand"]
    assert hand_pairs, [p.parts for p in report.pairs]
    assert hand_pairs[0].max_depth > 0
