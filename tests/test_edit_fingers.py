"""Finger intervals become the 12 actuated finger joints (mimic joints following), smoothly."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.agents.schemas import FingerInterval
from harmon.edit.compose import compose
from harmon.edit.fingers import finger_joints, finger_trajectory

FPS = 30.0
FINGERS = ("thumb", "index", "middle", "ring", "pinky")


def _entry(i, left=(0, 0, 0, 0, 0), right=(0, 0, 0, 0, 0), left_rot="outward", right_rot="outward"):
    values = {f"left_{f}": v for f, v in zip(FINGERS, left)} | {f"right_{f}": v for f, v in zip(FINGERS, right)}
    return FingerInterval(frame=(i, i + 1), left_thumb_rot=left_rot, right_thumb_rot=right_rot, **values)


def _curl(robot, motion, side, finger):
    joint = robot.spec.finger(side, finger)[0]
    return joint.fraction(motion.column(joint.joint))


@pytest.fixture
def thumbs_up(robot):
    from harmon.types import RobotMotion

    n = 91
    body = RobotMotion(
        "gr1t1",
        FPS,
        robot.joint_names,
        np.zeros((n, len(robot.joint_names))),
        np.tile([0, 0, 0.9], (n, 1)),
        np.tile([1.0, 0, 0, 0], (n, 1)),
    )
    sampled = np.array([0, 30, 60, 90])
    up = (0, 90, 90, 90, 90)
    traj = finger_trajectory([_entry(0, right=up), _entry(1, right=up), _entry(2)], sampled, n, FPS, robot)
    return compose(body, robot, None, traj), traj


def test_right_thumbs_up_bends_four_fingers_fully_with_the_thumb_straight(robot, thumbs_up):
    motion, _ = thumbs_up
    for finger in ("index", "middle", "ring", "pinky"):
        assert _curl(robot, motion, "right", finger)[30] == pytest.approx(1.0, abs=1e-6)
    assert abs(_curl(robot, motion, "right", "thumb")[30]) < 1e-6
    assert abs(motion.column("R_thumb_proximal_yaw_joint")[30]) < 1e-6  # turned outward
    assert np.allclose(motion.joint_pos[:, robot.indices(robot.spec.groups["left_hand"])], 0.0)
    assert _curl(robot, motion, "right", "index")[-1] == pytest.approx(0.0, abs=1e-6)  # open again


def test_mimic_joints_follow_and_speeds_respect_the_limits(robot, thumbs_up):
    motion, traj = thumbs_up
    assert np.allclose(robot.apply_mimic(motion.joint_pos), motion.joint_pos)
    assert motion.column("R_index_intermediate_joint")[30] == pytest.approx(
        0.975 * motion.column("R_index_proximal_joint")[30]
    )
    idx = robot.indices(traj.joint_names)
    speed = np.abs(np.diff(traj.values, axis=0)) * FPS
    assert np.all(speed <= robot.velocity[idx] + 1e-9)
    index = _curl(robot, motion, "right", "index")
    assert index[0] == 0.0 and 0.0 < index[3] < 1.0  # eases in from an open hand


def test_bend_degrees_scale_to_the_limit_and_inward_turns_the_thumb_across_the_palm(robot):
    sampled = np.array([0, 20])
    traj = finger_trajectory([_entry(0, left=(45, 45, 0, 0, 0), left_rot="inward")], sampled, 21, FPS, robot)
    names = finger_joints(robot)
    last = dict(zip(names, traj.values[-1]))
    assert last["L_index_proximal_joint"] == pytest.approx(0.5 * robot.lower[robot.index("L_index_proximal_joint")])
    assert last["L_thumb_proximal_pitch_joint"] == pytest.approx(
        0.5 * robot.upper[robot.index("L_thumb_proximal_pitch_joint")]
    )
    # inward: the thumb tip swings in front of the palm (toward the body's midline for a hanging arm)
    q = np.zeros((2, len(robot.joint_names)))
    q[1, robot.index("L_thumb_proximal_yaw_joint")] = last["L_thumb_proximal_yaw_joint"]
    conf = robot.to_q(np.zeros((2, 3)), np.tile([1.0, 0, 0, 0], (2, 1)), q)
    pos, _ = robot.frame_placements(conf, ["L_thumb_tip_link", "L_index_proximal_link"])
    assert pos[1, 0, 1] < pos[0, 0, 1] - 0.05  # left hand: palm faces -y, the thumb moved 5+ cm that way
