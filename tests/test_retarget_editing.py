"""The editing stage's entry points into the IK: wrist offsets re-solve only the frames they move,
never the base or the legs; a new upper body becomes the IK's targets."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.retarget import adjust_wrists, retarget, with_upper_body
from tests.edit_humans import arm_raise_human


@pytest.fixture(scope="module")
def raised(robot):
    """An arm raise, retargeted without the self-collision limit: a run of edited frames then rejoins
    the motion exactly (with the limit, a pair held at its safety distance can keep the frames after
    an edit a little apart, and the run goes on to the end)."""
    from harmon.retarget import IkConfig

    human = arm_raise_human(robot, side="r", peak_deg=90.0, frames=90)
    return retarget(human, robot, config=IkConfig(self_collision=False))


def _hand(robot, motion, side="right"):
    pos, _ = robot.motion_frames(motion, [robot.spec.keypoints[f"{side}_hand"]])
    return pos[:, 0]


def test_wrist_offsets_move_the_hand_only_where_they_are_non_zero(robot, raised):
    offset = np.zeros((raised.motion.num_frames, 3))
    offset[30:45, 2] = 0.10  # 10 cm up while the arm is held out
    edited = adjust_wrists(raised, {"right": offset}, robot=robot)
    before, after = _hand(robot, raised.motion), _hand(robot, edited.motion)
    rise = 100 * (after[40, 2] - before[40, 2])
    assert 7.0 < rise < 11.0, f"the right hand rose {rise:.1f} cm"
    assert np.array_equal(edited.motion.joint_pos[:30], raised.motion.joint_pos[:30])
    unchanged = np.all(edited.motion.joint_pos == raised.motion.joint_pos, axis=1)
    assert unchanged[-10:].all(), "frames long after the edit were solved again"
    assert np.max(np.linalg.norm(after[60:] - before[60:], axis=1)) < 0.01  # the hand is back where it was
    assert edited.report["edited_frames"] == 15
    assert (
        np.max(np.linalg.norm(_hand(robot, edited.motion, "left") - _hand(robot, raised.motion, "left"), axis=1)) < 0.01
    )


def test_wrist_offsets_never_move_the_base_or_the_legs(robot, raised):
    offset = np.tile([0.0, -0.15, 0.05], (raised.motion.num_frames, 1))
    edited = adjust_wrists(raised, {"left": offset}, robot=robot)
    legs = robot.group_indices("legs")
    assert np.array_equal(edited.motion.root_pos, raised.motion.root_pos)
    assert np.allclose(edited.motion.root_quat, raised.motion.root_quat, rtol=0, atol=1e-12)
    assert np.array_equal(edited.motion.joint_pos[:, legs], raised.motion.joint_pos[:, legs])
    assert raised.report["keypoint_error"] != edited.report["keypoint_error"]


def test_zero_offsets_change_nothing(robot, raised):
    edited = adjust_wrists(raised, {"left": np.zeros((raised.motion.num_frames, 3))}, robot=robot)
    assert np.array_equal(edited.motion.joint_pos, raised.motion.joint_pos)
    assert edited.report["edited_frames"] == 0


def test_a_new_upper_body_becomes_the_targets_of_the_tasks_it_moves(robot, raised):
    q = robot.reorder(raised.motion).copy()
    q[:, robot.group_indices("left_arm")] = robot.t_pose_joint_pos()[robot.group_indices("left_arm")]
    t_pose_arm = raised.motion.__class__(**{**raised.motion.__dict__, "joint_pos": robot.apply_mimic(q)})
    rebased = with_upper_body(raised, t_pose_arm, robot=robot)
    elbow, _ = robot.motion_frames(t_pose_arm, [robot.spec.retarget_frames["l_elbow"]])
    assert np.allclose(rebased.targets.positions["l_elbow"], elbow[:, 0])
    for name in ("pelvis", "l_knee", "r_ankle"):
        assert np.array_equal(rebased.targets.positions[name], raised.targets.positions[name])
    assert rebased.motion is t_pose_arm and rebased.q0 is None
    # solving the rebased result again with no offset keeps the T-pose arm
    again = adjust_wrists(rebased, {"left": np.full((raised.motion.num_frames, 3), 1e-9)}, robot=robot)
    arm = robot.group_indices("left_arm")
    assert np.max(np.abs(again.motion.joint_pos[:, arm] - t_pose_arm.joint_pos[:, arm])) < np.radians(3)


def test_a_re_solve_uses_the_ik_config_the_motion_was_retargeted_with(robot):
    """With loose right-arm tasks the raised hand ends 3 cm from where the default config puts it; an
    edit that re-solves every frame without moving any target must leave it there, not snap it to
    the default's solution."""
    from harmon.retarget import IkConfig
    from harmon.retarget.config import POSITION_COSTS

    human = arm_raise_human(robot, side="r", peak_deg=90.0, frames=60)
    loose = retarget(human, robot, config=IkConfig(position_costs={**POSITION_COSTS, "r_wrist": 0.1, "r_elbow": 0.1}))
    default = retarget(human, robot)
    apart = np.linalg.norm(_hand(robot, loose.motion) - _hand(robot, default.motion), axis=1).max()
    assert apart > 0.025, f"the two configs put the hand only {100 * apart:.1f} cm apart"
    edited = adjust_wrists(
        loose, {"right": np.full((60, 3), 1e-9)}, robot=robot
    )  # every frame re-solved, nothing moved
    moved = np.linalg.norm(_hand(robot, edited.motion) - _hand(robot, loose.motion), axis=1).max()
    assert moved < 0.002, f"the re-solve moved the hand {100 * moved:.1f} cm"
    assert edited.config == loose.config
