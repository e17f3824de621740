"""The output contract catches each kind of broken motion and accepts a sound one."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.evaluate.contract import check_contract
from harmon.kinematics import MotionKinematics
from harmon.robots import load_robot

FPS = 30.0
FRAMES = 60
STAND_Z = 0.9231  # [m] pelvis height that puts the GR1 soles on the floor with straight legs


def standing(frames: int = FRAMES, z=STAND_Z):
    robot = load_robot("gr1t1")
    q = np.zeros((frames, len(robot.joint_names)))
    pos = np.zeros((frames, 3))
    pos[:, 2] = z
    quat = np.tile([1.0, 0.0, 0.0, 0.0], (frames, 1))
    return robot, q, pos, quat


def build(robot, q, pos, quat, mimic=True):
    motion = robot.make_motion(FPS, q, pos, quat)
    if not mimic:  # keep the joint matrix exactly as given
        object.__setattr__(motion, "joint_pos", np.asarray(q, float))
    return motion


def checks(motion) -> set[str]:
    return set(check_contract(motion, load_robot("gr1t1")).checks_failed())


def test_a_standing_robot_meets_the_contract():
    robot, q, pos, quat = standing()
    motion = build(robot, q, pos, quat)
    soles = MotionKinematics.of(motion, robot).sole_height
    assert np.abs(soles).max() < 0.001  # the soles rest on the floor
    result = check_contract(motion, load_robot("gr1t1"))
    assert result.passed, result.summary()


def test_a_joint_beyond_its_limit():
    robot, q, pos, quat = standing()
    knee = robot.index("left_knee_pitch_joint")
    q[:, knee] = np.linspace(0.0, robot.upper[knee] + 0.05, FRAMES)
    result = check_contract(build(robot, q, pos, quat), robot)
    [v] = [v for v in result.violations if v.check == "joint_limits"]
    assert v.data["joint"] == "left_knee_pitch_joint" and v.data["frame"] == FRAMES - 1
    assert v.data["value"] == pytest.approx(robot.upper[knee] + 0.05)


def test_a_joint_exactly_at_its_limit_is_fine():
    robot, q, pos, quat = standing()
    q[:, robot.index("head_yaw_joint")] = np.linspace(0.0, robot.upper[robot.index("head_yaw_joint")], FRAMES)
    assert "joint_limits" not in checks(build(robot, q, pos, quat))


def test_a_too_fast_joint():
    robot, q, pos, quat = standing()
    elbow = robot.index("right_elbow_pitch_joint")
    q[30:, elbow] = -1.0  # 1 rad in one frame: 30 rad/s against a 7.3 rad/s limit
    result = check_contract(build(robot, q, pos, quat), robot)
    [v] = [v for v in result.violations if v.check == "joint_speed"]
    assert v.data["joint"] == "right_elbow_pitch_joint" and v.data["frame"] == 29
    assert v.data["speed"] == pytest.approx(30.0) and v.data["limit"] == pytest.approx(robot.velocity[elbow])


def test_fingers_use_the_documented_default_speed():
    robot, q, pos, quat = standing()
    j = robot.index("L_index_proximal_joint")
    q[:, j] = -np.minimum(np.arange(FRAMES) * 5.0 / FPS, 1.5)  # 5 rad/s: within the 6 rad/s default
    assert "joint_speed" not in checks(build(robot, q, pos, quat))
    q[:, j] = -np.minimum(np.arange(FRAMES) * 8.0 / FPS, 1.5)  # 8 rad/s: too fast
    assert "joint_speed" in checks(build(robot, q, pos, quat))


def test_mimic_joints_off_their_rule():
    robot, q, pos, quat = standing()
    q[:, robot.index("R_index_proximal_joint")] = -1.0
    q = robot.apply_mimic(q)
    q[:, robot.index("R_index_intermediate_joint")] = -0.2  # the rule gives -0.975
    result = check_contract(build(robot, q, pos, quat, mimic=False), robot)
    [v] = [v for v in result.violations if v.check == "mimic"]
    assert v.data["joint"] == "R_index_intermediate_joint" and v.data["error"] == pytest.approx(0.775)


def test_a_sole_three_centimetres_below_the_floor():
    robot, q, pos, quat = standing()
    pos[20:40, 2] -= 0.03
    result = check_contract(build(robot, q, pos, quat), robot)
    sunk = [v for v in result.violations if v.check == "sole_below_floor"]
    assert {v.data["foot"] for v in sunk} == {"left", "right"}
    assert all(v.data["depth_m"] == pytest.approx(0.03, abs=1e-3) for v in sunk)


def test_a_tilted_foot_digging_its_toe_in():
    robot, q, pos, quat = standing()
    q[:, robot.index("right_ankle_pitch_joint")] = 0.3  # toe down about 5 cm
    result = check_contract(build(robot, q, pos, quat), robot)
    [v] = [v for v in result.violations if v.check == "sole_below_floor"]
    assert v.data["foot"] == "right" and v.data["depth_m"] > 0.04


def test_a_floating_robot():
    robot, q, pos, quat = standing(z=STAND_Z + 0.10)
    result = check_contract(build(robot, q, pos, quat), robot)
    assert "floating" in result.checks_failed()
    assert any("off the floor for 2.00 s" in v.message for v in result.violations)


def test_a_jump_flight_is_not_floating_but_a_long_hover_is():
    robot, q, pos, quat = standing()
    pos[20:29, 2] += 0.08  # 0.3 s in the air
    assert "floating" not in checks(build(robot, q, pos, quat))
    robot, q, pos, quat = standing()
    pos[20:44, 2] += 0.08  # 0.8 s in the air
    assert "floating" in checks(build(robot, q, pos, quat))


def test_pelvis_off_the_origin_or_turned_at_frame_zero():
    robot, q, pos, quat = standing()
    pos[:, 0] += 0.05
    result = check_contract(build(robot, q, pos, quat), robot)
    [v] = [v for v in result.violations if v.check == "initial_pose"]
    assert v.data["x"] == pytest.approx(0.05)
    robot, q, pos, quat = standing()
    yaw = np.radians(10)
    quat[:] = [np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)]
    [v] = [v for v in check_contract(build(robot, q, pos, quat), robot).violations if v.check == "initial_pose"]
    assert v.data["yaw_deg"] == pytest.approx(10.0)


def test_non_finite_values_and_non_unit_quaternions():
    robot, q, pos, quat = standing()
    motion = build(robot, q, pos, quat)
    bad = motion.joint_pos.copy()
    bad[5, 3] = np.nan
    object.__setattr__(motion, "joint_pos", bad)
    result = check_contract(motion, load_robot("gr1t1"))
    assert result.checks_failed() == ["finite"] and result.violations[0].data["first_frame"] == 5
    motion = build(robot, q, pos, quat)
    object.__setattr__(motion, "root_quat", motion.root_quat * 1.01)
    assert "unit_quaternion" in checks(motion)


def test_a_motion_missing_joints():
    robot, q, pos, quat = standing()
    motion = build(robot, q, pos, quat)
    object.__setattr__(motion, "joint_names", motion.joint_names[:-1])
    object.__setattr__(motion, "joint_pos", motion.joint_pos[:, :-1])
    result = check_contract(motion, load_robot("gr1t1"))
    assert result.checks_failed() == ["joint_names"]
    assert result.violations[0].data["missing"] == ["R_thumb_distal_joint"]
