"""IK retargeting on real HumanML3D motion and on constructed poses."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.motion.canonical import canonicalize, yup_to_zup
from harmon.retarget import retarget
from harmon.retarget.floor import lowest_sole
from harmon.retarget.robot_keypoints import t_pose_keypoints
from harmon.skeleton import INDEX
from harmon.types import HumanMotion


@pytest.fixture(scope="module")
def hml_result(shared_data):
    joints = np.load(shared_data / "humanml3d" / "012314_joints.npy")
    human = HumanMotion(canonicalize(yup_to_zup(joints)), fps=20, source="012314_joints.npy")
    return retarget(human, "gr1t1")


def _soles(robot, motion):
    pos, rot = robot.motion_frames(motion, list(robot.spec.foot_frames))
    return lowest_sole(robot, pos[:, 0], rot[:, 0]), lowest_sole(robot, pos[:, 1], rot[:, 1])


def test_keypoints_follow_the_human_within_4cm_on_average(hml_result):
    err = hml_result.report["keypoint_error"]
    assert err["mean_cm"] < 4.0
    for group in ("left_arm", "right_arm", "legs"):
        assert err["groups"][group]["mean_cm"] < 5.0


def test_motion_respects_joint_and_velocity_limits(hml_result, robot):
    m = hml_result.motion
    q = robot.reorder(m)
    assert np.all(q >= robot.lower - 1e-6) and np.all(q <= robot.upper + 1e-6)
    speed = np.abs(np.diff(q, axis=0)) * m.fps
    assert np.all(speed <= robot.velocity * 1.01), f"max speed ratio {np.max(speed / robot.velocity):.2f}"


def test_mimic_joints_follow_their_rule(hml_result, robot):
    q = robot.reorder(hml_result.motion)
    for rule in robot.mimic:
        assert np.allclose(q[:, robot.index(rule.joint)], rule.multiplier * q[:, robot.index(rule.source)] + rule.offset)


def test_soles_touch_the_floor_and_never_sink_more_than_1cm(hml_result, robot):
    left, right = _soles(robot, hml_result.motion)
    lowest = np.minimum(left, right)
    assert lowest.min() > -0.01
    for side, sole in (("left", left), ("right", right)):
        stance = hml_result.targets.stance[side]
        if stance.any():
            assert np.percentile(np.abs(sole[stance]), 90) < 0.01, f"{side} foot floats while standing"


def test_pelvis_starts_over_origin_facing_plus_x(hml_result):
    m = hml_result.motion
    assert np.allclose(m.root_pos[0, :2], 0.0, atol=1e-6)
    w, x, y, z = m.root_quat[0]
    yaw = np.degrees(np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
    assert abs(yaw) < 0.5


def _standing_human(robot, arm_up: str | None = None, frames: int = 30) -> HumanMotion:
    """A robot-proportioned human standing in a T pose lowered to the sides, one arm optionally up."""
    kp = t_pose_keypoints(robot)
    joints = np.zeros((22, 3))
    for name, pos in kp.items():
        joints[INDEX[name]] = pos
    # arms down: elbows and wrists straight below the shoulders
    for side in ("l", "r"):
        sh = kp[f"{side}_shoulder"]
        joints[INDEX[f"{side}_elbow"]] = sh + [0, 0, -0.25]
        joints[INDEX[f"{side}_wrist"]] = sh + [0, 0, -0.49]
        joints[INDEX[f"{side}_collar"]] = (sh + kp["spine3"]) / 2
        joints[INDEX[f"{side}_foot"]] = kp[f"{side}_ankle"] + [0.12, 0, -0.04]
    if arm_up:
        sh = kp[f"{arm_up}_shoulder"]
        joints[INDEX[f"{arm_up}_elbow"]] = sh + [0, 0, 0.25]
        joints[INDEX[f"{arm_up}_wrist"]] = sh + [0, 0, 0.49]
    joints[INDEX["spine1"]] = kp["spine3"] * 0.33
    joints[INDEX["spine2"]] = kp["spine3"] * 0.66
    joints[INDEX["neck"]] = (kp["spine3"] + kp["head"]) / 2
    joints[INDEX["head"]] = kp["head"]
    joints[:, 2] -= joints[:, 2].min()
    return HumanMotion(np.repeat(joints[None], frames, axis=0), fps=30)


def test_raised_right_arm_lifts_the_right_hand_above_the_head(robot):
    result = retarget(_standing_human(robot, arm_up="r"), robot)
    pos, _ = robot.motion_frames(result.motion, ["right_end_effector_link", "left_end_effector_link", "head_pitch_link"])
    right, left, head = pos[-1]
    assert right[2] > head[2] + 0.1, f"right hand {100 * (right[2] - head[2]):.0f} cm above head"
    assert left[2] < head[2] - 0.4


def test_standing_pose_has_straight_legs_and_pelvis_near_robot_height(robot):
    result = retarget(_standing_human(robot), robot)
    z = result.motion.root_pos[:, 2]
    assert 0.85 < z.mean() < 0.95  # GR1 pelvis stands ~0.92 m above its soles
    assert result.report["keypoint_error"]["mean_cm"] < 2.0
