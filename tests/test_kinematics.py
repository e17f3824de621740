"""One kinematics sweep gives exactly the numbers the three sweeps it replaced gave (quality's sample,
the evaluation's keypoints, the agents' observation), on the GR1 and on a robot of another shape."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.agents.observation import CHEST_FORWARD, CHEST_UP, observe
from harmon.geometry import matrix_heading, rot_z, world_to_heading
from harmon.kinematics import MotionKinematics
from harmon.quality.sample import MotionSample
from harmon.robots import load_robot
from harmon.robots.soles import lowest_point

FRAMES = 40


def turning_wave(robot):
    """The robot moves 0.4 m while turning 120 degrees, raising its right arm and bending a leg."""
    t = np.linspace(0.0, 1.0, FRAMES)
    q = np.zeros((FRAMES, len(robot.joint_names)))
    arm = robot.spec.groups["right_arm"]
    q[:, robot.index(arm[0])] = -1.2 * t
    q[:, robot.index(robot.spec.groups["legs"][3])] = 0.3 * np.sin(6 * t)
    yaw = np.radians(120.0) * t
    quat = np.stack([np.cos(yaw / 2), np.zeros_like(yaw), np.zeros_like(yaw), np.sin(yaw / 2)], axis=1)
    root = np.stack([0.4 * t, 0.1 * t, np.full(FRAMES, 0.9)], axis=1)
    return robot.make_motion(30.0, robot.clip(q), root, quat)


@pytest.fixture(params=["gr1t1", "gr3"])
def case(request):
    robot = load_robot(request.param)
    motion = turning_wave(robot)
    return robot, motion, MotionKinematics.of(motion, robot)


def test_keypoints_body_frame_and_soles_match_the_evaluation_sweep(case):
    robot, motion, kin = case
    names = list(robot.spec.keypoints)
    pos, rot = robot.motion_frames(motion, [robot.spec.keypoints[k] for k in names])
    neutral = robot.neutral_rotations([robot.spec.keypoints[k] for k in names])
    assert kin.keypoints == tuple(names)
    np.testing.assert_allclose(kin.keypoint_pos, pos, atol=1e-12)
    pelvis = names.index("pelvis")
    yaw = np.unwrap(matrix_heading(rot[:, pelvis] @ neutral[pelvis].T))
    origin = pos[:, pelvis] * [1.0, 1.0, 0.0]
    body = np.einsum("tij,tkj->tki", rot_z(-yaw), pos - origin[:, None])
    np.testing.assert_allclose(kin.pelvis_yaw, yaw, atol=1e-12)
    np.testing.assert_allclose(kin.body_pos, body, atol=1e-12)
    head = names.index("head")
    np.testing.assert_allclose(kin.rotation("head"), rot[:, head] @ neutral[head].T, atol=1e-12)
    for side, foot in enumerate(("left_foot", "right_foot")):
        k = names.index(foot)
        low = lowest_point(robot, robot.spec.keypoints[foot], pos[:, k], rot[:, k])
        np.testing.assert_allclose(kin.sole_height[:, side], low, atol=1e-12)


def test_frames_configurations_and_sole_corners_match_the_quality_sweep(case):
    robot, motion, kin = case
    spec = robot.spec
    names = tuple(spec.retarget_frames)
    q = robot.to_q(motion.root_pos, motion.root_quat, robot.reorder(motion))
    pos, rot = robot.frame_placements(q, [*(spec.retarget_frames[n] for n in names), *spec.foot_frames])
    k = len(names)
    corners = np.stack(
        [pos[:, k + i, None] + np.einsum("tij,cj->tci", rot[:, k + i], spec.sole.corners()) for i in (0, 1)], 1
    )
    sample = MotionSample.of(motion, robot, kinematics=kin)
    np.testing.assert_array_equal(sample.q, q)
    assert sample.names == names
    for j, name in enumerate(names):
        np.testing.assert_allclose(sample.position(name), pos[:, j], atol=1e-12)
    np.testing.assert_allclose(sample.corners, corners, atol=1e-12)
    assert sample.sole_height.min() == pytest.approx(kin.sole_height.min())


def test_the_agents_observation_reads_the_same_sweep(case):
    robot, motion, kin = case
    spec = robot.spec
    names = list(spec.keypoints)
    frames = [spec.keypoints[k] for k in names] + [spec.retarget_frames["l_hip"], spec.retarget_frames["r_hip"]]
    pos, rot = robot.motion_frames(motion, frames)
    torso = names.index("torso")
    chest = pos[:, torso] + CHEST_FORWARD * rot[:, torso, :, 0] + CHEST_UP * rot[:, torso, :, 2]
    pos = np.concatenate([pos, chest[:, None]], axis=1)
    yaw = matrix_heading(rot[:, names.index("pelvis")])  # the observation's own heading, before
    origin = pos[:, names.index("pelvis")] * [1.0, 1.0, 0.0]
    body = world_to_heading(pos - origin[:, None], yaw[:, None])
    obs = observe(motion, robot, count=5, kinematics=kin)
    for i, name in enumerate([*names, "left_hip", "right_hip", "chest"]):
        np.testing.assert_allclose(obs.points[name], body[obs.sampled, i], atol=1e-9)
        np.testing.assert_allclose(obs.world[name], pos[obs.sampled, i], atol=1e-12)
    np.testing.assert_allclose(np.cos(obs.heading), np.cos(yaw[obs.sampled]), atol=1e-12)
    assert obs.deviation["right"].max() > 0.3  # [m] the raised hand moved in the body frame


def test_the_longest_flight_is_the_longest_run_with_both_soles_up(case):
    robot = case[0]
    q = np.zeros((FRAMES, len(robot.joint_names)))
    still = robot.make_motion(30.0, q, np.tile([0.0, 0.0, 1.0], (FRAMES, 1)), np.tile([1.0, 0, 0, 0], (FRAMES, 1)))
    root = still.root_pos.copy()
    root[:, 2] -= MotionKinematics.of(still, robot).sole_height.min()  # the soles on the floor
    root[5:9, 2] += 0.2
    root[20:32, 2] += 0.2
    jumping = MotionKinematics.of(robot.make_motion(30.0, q, root, still.root_quat), robot)
    assert jumping.longest_flight(0.03) == (20, 32)
    assert jumping.longest_flight(0.5) is None
