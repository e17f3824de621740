"""IK retargeting on real HumanML3D motion and on constructed poses."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.motion.canonical import canonicalize, yup_to_zup
from harmon.retarget import retarget
from harmon.retarget.floor import lowest_sole
from harmon.retarget.retarget import get_retargeter
from harmon.robots import load_robot
from harmon.skeleton import INDEX
from harmon.types import HumanMotion
from tests.edit_humans import LOWER, UPPER, arm_raise_human, standing_pose


@pytest.fixture(scope="module")
def hml_result(shared_data):
    joints = np.load(shared_data / "humanml3d" / "012314_joints.npy")
    human = HumanMotion(canonicalize(yup_to_zup(joints)), fps=20, source="012314_joints.npy")
    return retarget(human, load_robot("gr1t1"))


def _soles(robot, motion):
    pos, rot = robot.motion_frames(motion, list(robot.spec.foot_frames))
    left, right = robot.spec.foot_frames
    return lowest_sole(robot, left, pos[:, 0], rot[:, 0]), lowest_sole(robot, right, pos[:, 1], rot[:, 1])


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
        assert np.allclose(
            q[:, robot.index(rule.joint)], rule.multiplier * q[:, robot.index(rule.source)] + rule.offset
        )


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
    """A robot-proportioned human standing with the arms down, one arm optionally straight up."""
    joints = standing_pose(robot)
    if arm_up:
        sh = joints[INDEX[f"{arm_up}_shoulder"]].copy()
        joints[INDEX[f"{arm_up}_elbow"]] = sh + [0, 0, UPPER]
        joints[INDEX[f"{arm_up}_wrist"]] = sh + [0, 0, UPPER + LOWER]
    return HumanMotion(np.repeat(joints[None], frames, axis=0), fps=30)


def test_raised_right_arm_lifts_the_right_hand_above_the_head(robot):
    result = retarget(_standing_human(robot, arm_up="r"), robot)
    pos, _ = robot.motion_frames(
        result.motion, ["right_end_effector_link", "left_end_effector_link", "head_pitch_link"]
    )
    right, left, head = pos[-1]
    assert right[2] > head[2] + 0.1, f"right hand {100 * (right[2] - head[2]):.0f} cm above head"
    assert left[2] < head[2] - 0.4


def test_standing_pose_has_straight_legs_and_pelvis_near_robot_height(robot):
    result = retarget(_standing_human(robot), robot)
    z = result.motion.root_pos[:, 2]
    assert 0.85 < z.mean() < 0.95  # GR1 pelvis stands ~0.92 m above its soles
    assert result.report["keypoint_error"]["mean_cm"] < 2.0


@pytest.fixture(scope="module")
def arm_targets(robot):
    from harmon.retarget.placement import align
    from harmon.retarget.shape_fit import fit_segments
    from harmon.retarget.targets import build_targets

    human = arm_raise_human(robot, side="r", peak_deg=120.0, frames=150)
    return align(build_targets(fit_segments(human, robot).human, robot))


def test_partial_resolve_matches_a_full_solve_and_keeps_the_frames_it_did_not_touch(robot, arm_targets):
    from harmon.retarget import IkConfig

    retargeter = get_retargeter(robot, IkConfig(self_collision=False))  # no pair held at its safety distance
    before = retargeter.solve(arm_targets)
    lift = np.zeros((arm_targets.num_frames, 3))
    lift[20:35, 2] = 0.05  # the right wrist 5 cm higher for half a second, while it rises
    moved = arm_targets.offset("r_wrist", lift)
    changed = np.any(lift != 0, axis=1)
    partial = retargeter.resolve(moved, before, changed)
    full = retargeter.solve(moved)
    assert np.max(np.abs(partial.q - full.q)) < 2e-3
    assert np.array_equal(partial.q[:20], before.q[:20])
    assert partial.steps < full.steps
    # the run rejoined the earlier solution and stopped: the end is the earlier solution, untouched
    assert np.array_equal(partial.q[-10:], before.q[-10:])
    wrist = partial.frames.index(robot.spec.retarget_frames["r_wrist"])
    higher = partial.positions[30, wrist, 2] - before.positions[30, wrist, 2]
    assert 3.0 < 100 * higher < 6.0, f"the wrist rose {100 * higher:.1f} cm"


def test_upper_body_solve_holds_base_and_legs_exactly(robot, arm_targets):
    retargeter = get_retargeter(robot)
    hold = retargeter.solve(arm_targets).q
    moved = arm_targets.offset("l_wrist", np.tile([0.1, 0.0, 0.1], (arm_targets.num_frames, 1)))
    solution = retargeter.solve_upper_body(moved, hold)
    legs = robot.spec.groups["legs"]
    cols = [7 + retargeter.joint_names.index(j) for j in legs]
    assert np.array_equal(solution.q[:, :7], hold[:, :7])
    assert np.array_equal(solution.q[:, cols], hold[:, cols])
    arm = [7 + retargeter.joint_names.index(j) for j in robot.spec.groups["left_arm"]]
    assert np.max(np.abs(solution.q[:, arm] - hold[:, arm])) > 0.1


def test_report_records_the_ik_configuration(robot):
    from harmon.retarget import IkConfig

    result = retarget(_standing_human(robot), robot)
    recorded = result.report["ik_config"]
    assert recorded == IkConfig().as_dict()
    assert recorded["position_costs"]["l_ankle"] == 2.0 and recorded["solver"] == "daqp"
    stiff = retarget(_standing_human(robot), robot, config=IkConfig(max_iterations=1))
    assert stiff.report["ik_config"]["max_iterations"] == 1


@pytest.mark.parametrize("text", ["someone squats down and then jumps", "a person jumps twice", "a person jumps"])
def test_a_motion_that_ends_standing_ends_standing(robot, text):
    """Arms swung faster than the shoulders can follow used to flip onto another branch and stay there,
    leaving the robot crouched (pelvis 0.81 m for 0.92 m) after repeated jumps."""
    from harmon.motion.generators import get_generator

    human = get_generator("composer").generate(text, seed=0).human
    result = retarget(human, robot)
    pelvis, target = result.motion.root_pos[-1, 2], result.targets.positions["pelvis"][-1, 2]
    assert abs(pelvis - target) < 0.02, f"pelvis ends at {pelvis:.3f} m, the human's scaled height is {target:.3f} m"
    knee = np.degrees(result.motion.column("left_knee_pitch_joint")[-1])
    assert knee < 30, f"the knee ends bent {knee:.0f} deg"
    speed = np.abs(np.diff(robot.reorder(result.motion), axis=0)) * result.motion.fps
    assert np.all(speed <= robot.velocity * 1.001)
