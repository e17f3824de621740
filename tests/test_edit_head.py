"""Head keyframes become head joint angles whose effect is measured by forward kinematics."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.agents.schemas import HeadKeyframe
from harmon.edit.head import head_mapping, head_trajectory

FPS = 30.0


def _keys(*rows):
    return [HeadKeyframe(keyframe=f, head_pitch=p, head_yaw=y, head_roll=r) for f, p, y, r in rows]


def _head_angles(robot, traj, frames):
    """(len(frames), 3) [deg] yaw (+ left), elevation (+ up), roll (+ toward the right shoulder)."""
    q = np.zeros((len(frames), len(robot.joint_names)))
    q[:, robot.indices(traj.joint_names)] = traj.values[frames]
    conf = robot.to_q(np.zeros((len(frames), 3)), np.tile([1.0, 0, 0, 0], (len(frames), 1)), q)
    _, rot = robot.frame_placements(conf, [robot.spec.keypoints["torso"], robot.spec.keypoints["head"]])
    rel = np.einsum("tji,tjk->tik", rot[:, 0], rot[:, 1])  # head in the torso frame
    gaze, up = rel[:, :, 0], rel[:, :, 2]
    yaw = np.degrees(np.arctan2(gaze[:, 1], gaze[:, 0]))
    elevation = np.degrees(np.arcsin(np.clip(gaze[:, 2], -1, 1)))
    roll = np.degrees(np.arctan2(rel[:, 2, 1], rel[:, 2, 2]))
    return np.stack([yaw, elevation, roll], axis=1), up


def test_yaw_60_at_keyframe_10_looks_60_degrees_left_at_frame_10(robot):
    traj = head_trajectory(_keys((0, 0, 0, 0), (10, 0, 60, 0), (40, 0, 0, 0)), 60, FPS, robot)
    angles, _ = _head_angles(robot, traj, [0, 10, 40])
    assert angles[1, 0] == pytest.approx(60.0, abs=2.0)
    assert abs(angles[0, 0]) < 0.5 and abs(angles[2, 0]) < 0.5


def test_negative_pitch_looks_up_and_positive_roll_tilts_toward_the_right_shoulder(robot):
    traj = head_trajectory(_keys((0, 0, 0, 0), (15, -20, 0, 0), (30, 0, 0, 15)), 40, FPS, robot)
    angles, up = _head_angles(robot, traj, [15, 30])
    assert angles[0, 1] == pytest.approx(20.0, abs=1.0)  # gaze 20 degrees above the horizon
    assert angles[1, 2] == pytest.approx(15.0, abs=1.0)
    assert up[1, 1] < -0.2  # the head's top leans toward -y, the robot's right


def test_gr1_head_signs_found_by_kinematics(robot):
    mapping = head_mapping(robot)
    assert mapping.joints == {"yaw": "head_yaw_joint", "pitch": "head_pitch_joint", "roll": "head_roll_joint"}
    assert mapping.signs == {"yaw": 1.0, "pitch": 1.0, "roll": 1.0}


def test_smooth_within_velocity_and_position_limits(robot):
    # a 140 degree swing in one frame is faster than the joint allows: it is slowed, not passed on
    traj = head_trajectory(_keys((0, 0, 0, 0), (5, 20, 70, -20), (6, -20, -70, 20)), 30, FPS, robot)
    idx = robot.indices(traj.joint_names)
    speed = np.abs(np.diff(traj.values, axis=0)) * FPS
    assert np.all(speed <= robot.velocity[idx] + 1e-9)
    assert np.all(traj.values >= robot.lower[idx] - 1e-12) and np.all(traj.values <= robot.upper[idx] + 1e-12)
    held = head_trajectory(_keys((0, 0, 0, 0), (10, 0, 30, 0)), 30, FPS, robot)
    assert np.allclose(held.values[10:], held.values[10])  # the last keyframe holds to the end
    steps = np.diff(held.values[:11, traj.joint_names.index("head_yaw_joint")])
    assert np.all(steps >= -1e-12)  # no overshoot or reversal between keyframes
