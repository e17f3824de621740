"""Evaluation signals from GR1 forward kinematics: signs, units and frames a user relies on."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.evaluate.signals import Signals, UnknownSignalError
from harmon.kinematics import MotionKinematics
from harmon.robots import load_robot

FPS = 30.0
STAND_Z = 0.923  # [m] pelvis height with straight legs and soles on the floor


def yaw_quat(yaw: np.ndarray) -> np.ndarray:
    """(T, 4) wxyz rotations about z by ``yaw`` (T,) [rad]."""
    return np.stack([np.cos(yaw / 2), np.zeros_like(yaw), np.zeros_like(yaw), np.sin(yaw / 2)], axis=1)


def make(frames: int = 30, joints: dict | None = None, root_pos=None, yaw=None):
    """A GR1 motion ramping each joint linearly from 0 to its value (or following a (T,) array)."""
    robot = load_robot("gr1t1")
    q = np.zeros((frames, len(robot.joint_names)))
    for name, value in (joints or {}).items():
        q[:, robot.index(name)] = value if np.ndim(value) else np.linspace(0.0, value, frames)
    pos = np.tile([0.0, 0.0, STAND_Z], (frames, 1)) if root_pos is None else np.asarray(root_pos, float)
    yaw = np.zeros(frames) if yaw is None else np.asarray(yaw, float)
    return robot.make_motion(FPS, q, pos, yaw_quat(yaw))


def gr1_signals(motion) -> Signals:
    return Signals(motion, load_robot("gr1t1"))


def gaze_and_up(motion):
    """World forward (x) and up (z) axes of the GR1 head frame at the last frame."""
    rot = MotionKinematics.of(motion, load_robot("gr1t1")).frame_rotation("head")[-1]
    return rot[:, 0], rot[:, 2]


def test_positive_head_yaw_joint_looks_left():
    motion = make(joints={"head_yaw_joint": np.radians(30)})
    s = gr1_signals(motion)
    assert s["head.yaw"][-1] == pytest.approx(30.0, abs=1e-6)
    assert abs(s["head.pitch"][-1]) < 1e-6 and abs(s["head.roll"][-1]) < 1e-6
    gaze, _ = gaze_and_up(motion)
    assert gaze[1] > 0.45  # the head faces toward +y, the robot's left


def test_negative_head_pitch_joint_looks_up():
    motion = make(joints={"head_pitch_joint": np.radians(-20)})
    assert gr1_signals(motion)["head.pitch"][-1] == pytest.approx(20.0, abs=1e-6)
    gaze, _ = gaze_and_up(motion)
    assert gaze[2] > 0.3  # the gaze rises above the horizon
    down = make(joints={"head_pitch_joint": np.radians(25)})
    assert gr1_signals(down)["head.pitch"][-1] == pytest.approx(-25.0, abs=1e-6)


def test_positive_head_roll_joint_tilts_toward_the_right_shoulder():
    motion = make(joints={"head_roll_joint": np.radians(15)})
    assert gr1_signals(motion)["head.roll"][-1] == pytest.approx(15.0, abs=1e-6)
    _, up = gaze_and_up(motion)
    assert up[1] < -0.2  # the top of the head moves toward -y, the robot's right


def test_head_signals_are_relative_to_the_torso():
    motion = make(joints={"waist_yaw_joint": 0.5, "waist_pitch_joint": 0.3}, yaw=np.full(30, 1.0))
    s = gr1_signals(motion)
    for name in ("head.yaw", "head.pitch", "head.roll"):
        assert np.abs(s[name]).max() < 1e-6


def test_waist_pitch_leans_the_torso_forward():
    motion = make(joints={"waist_pitch_joint": np.radians(35)})
    s = gr1_signals(motion)
    assert s["torso.pitch"][-1] == pytest.approx(35.0, abs=1e-6)
    assert s["pos.head.x"][-1] > 0.15  # the head moves ahead of the pelvis
    back = make(joints={"waist_pitch_joint": np.radians(-20)})
    assert gr1_signals(back)["torso.pitch"][-1] == pytest.approx(-20.0, abs=1e-6)


def test_torso_pitch_follows_the_torso_when_the_waist_twists():
    motion = make(joints={"waist_yaw_joint": np.full(30, 0.8), "waist_pitch_joint": np.radians(30)})
    assert gr1_signals(motion)["torso.pitch"][-1] == pytest.approx(30.0, abs=1e-6)


def test_root_yaw_of_a_left_turn_is_positive_and_unwrapped():
    s = gr1_signals(make(frames=60, yaw=np.linspace(0, np.radians(90), 60)))
    assert s["root.yaw"][-1] == pytest.approx(90.0, abs=1e-6)
    spin = gr1_signals(make(frames=60, yaw=np.linspace(0, np.radians(-300), 60)))
    assert spin["root.yaw"][-1] == pytest.approx(-300.0, abs=1e-6)  # past -180 without a jump


def test_root_displacement_is_in_the_initial_heading_frame():
    frames = 40
    pos = np.tile([0.0, 0.0, STAND_Z], (frames, 1))
    pos[:, 1] = np.linspace(0, 1.0, frames)  # along world +y, the way the robot faces
    s = gr1_signals(make(frames=frames, root_pos=pos, yaw=np.full(frames, np.pi / 2)))
    assert s["root.x"][-1] == pytest.approx(1.0, abs=1e-9)
    assert abs(s["root.y"][-1]) < 1e-9
    assert s["root.z"][-1] == pytest.approx(STAND_Z)


def test_keypoints_are_in_the_body_frame():
    frames = 10
    pos = np.tile([2.0, -1.0, STAND_Z], (frames, 1))
    s = gr1_signals(make(frames=frames, root_pos=pos, yaw=np.full(frames, np.radians(135))))
    assert s["pos.left_hand.y"][-1] == pytest.approx(0.227, abs=0.005)  # left stays +y
    assert s["pos.right_hand.y"][-1] == pytest.approx(-0.227, abs=0.005)
    assert abs(s["pos.pelvis.x"][-1]) < 1e-9 and s["pos.pelvis.z"][-1] == pytest.approx(STAND_Z)
    assert s["pos.head.z"][-1] == pytest.approx(STAND_Z + 0.644, abs=0.005)
    assert s["dist.left_hand.right_hand"][-1] == pytest.approx(0.454, abs=0.005)


def test_raising_the_right_arm_lifts_the_right_hand_above_the_head():
    s = gr1_signals(make(joints={"right_shoulder_pitch_joint": -2.7}))
    assert s["pos.right_hand.z"][-1] > s["pos.head.z"][-1] + 0.05
    assert s["pos.left_hand.z"][-1] < s["pos.left_shoulder.z"][-1]
    forward = gr1_signals(make(joints={"right_shoulder_pitch_joint": -np.pi / 2}))
    assert forward["pos.right_hand.x"][-1] > 0.45  # arm straight ahead


def test_curl_is_zero_open_and_one_fully_bent():
    robot = load_robot("gr1t1")
    index = robot.lower[robot.index("R_index_proximal_joint")]  # bends toward negative angles
    thumb = robot.upper[robot.index("L_thumb_proximal_pitch_joint")]  # bends toward positive angles
    s = gr1_signals(make(joints={"R_index_proximal_joint": index, "L_thumb_proximal_pitch_joint": thumb}))
    assert s["curl.right_index"][0] == 0.0 and s["curl.right_index"][-1] == pytest.approx(1.0)
    assert s["curl.left_thumb"][-1] == pytest.approx(1.0)
    assert s["curl.right_index"][15] == pytest.approx(15 / 29)
    assert np.abs(s["curl.left_index"]).max() == 0.0


def test_time_counts_seconds():
    s = gr1_signals(make(frames=31))
    assert s["time"][-1] == pytest.approx(1.0)


def test_unknown_signal_lists_the_valid_grammar():
    s = gr1_signals(make(frames=3))
    with pytest.raises(UnknownSignalError) as info:
        s["pos.nose.z"]
    assert "pos.K.x|y|z" in str(info.value) and "left_hand" in str(info.value)
    assert "dist.head.left_hand" in info.value.valid
