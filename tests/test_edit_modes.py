"""Harmon and the paper's baselines, offline: which joints each mode moves."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.edit import edit_motion
from harmon.errors import UnknownNameError
from harmon.retarget import retarget
from tests.edit_humans import arm_raise_human

TEXT = "a person raises the right hand above the head, makes a fist with the right hand and nods"


@pytest.fixture(scope="module")
def side_raise(robot):
    """The prior only lifts the right arm to 70 degrees sideways: short of "above the head"."""
    return retarget(arm_raise_human(robot, "r", peak_deg=70.0), robot)


def _cols(robot, *groups):
    return robot.indices([j for g in groups for j in robot.spec.groups[g]])


def _right_above_head(robot, motion):
    pos, _ = robot.motion_frames(motion, [robot.spec.keypoints["right_hand"], robot.spec.keypoints["head"]])
    return np.sum(pos[:, 0, 2] > pos[:, 1, 2]) / motion.fps  # [s]


def test_harmon_lifts_the_hand_above_the_head_and_adds_fist_and_nod(robot, side_raise, tmp_path):
    result = edit_motion(side_raise.motion, text=TEXT, robot=robot, out_dir=tmp_path, retarget=side_raise)
    assert _right_above_head(robot, side_raise.motion) == 0.0
    assert _right_above_head(robot, result.motion) >= 0.5
    assert result.report["adjusted"] and result.report["success"]
    assert 1 <= len(result.report["rounds"]) - 1 <= 2
    pitch = result.motion.column("head_pitch_joint")
    assert pitch.max() > np.radians(10)  # nodding down
    fist = result.motion.column("R_middle_proximal_joint")
    assert fist.min() == pytest.approx(robot.lower[robot.index("R_middle_proximal_joint")])
    feet = list(robot.spec.foot_frames)
    before, _ = robot.motion_frames(side_raise.motion, feet)
    after, _ = robot.motion_frames(result.motion, feet)
    assert np.abs(after - before).max() < 0.01  # the feet stay where they were
    assert sorted(p.name for p in (tmp_path / "agents").iterdir())[0] == "adjust_round1.json"


def test_retarget_only_keeps_the_arms_and_adds_head_and_fingers(robot, side_raise, tmp_path):
    result = edit_motion(
        side_raise.motion, text=TEXT, robot=robot, out_dir=tmp_path, retarget=side_raise, mode="retarget-only"
    )
    body = _cols(robot, "legs", "waist", "left_arm", "right_arm")
    assert np.array_equal(result.motion.joint_pos[:, body], side_raise.motion.joint_pos[:, body])
    assert result.report["rounds"] == [] and result.report["classify"] is None
    assert result.motion.column("head_pitch_joint").max() > np.radians(10)
    assert result.motion.column("R_index_proximal_joint").min() < -1.5


def test_no_head_finger_edits_the_arm_with_head_and_fingers_at_zero(robot, side_raise, tmp_path):
    result = edit_motion(
        side_raise.motion, text=TEXT, robot=robot, out_dir=tmp_path, retarget=side_raise, mode="no-head-finger"
    )
    assert np.all(result.motion.joint_pos[:, _cols(robot, "head", "left_hand", "right_hand")] == 0.0)
    assert np.all(result.motion.column("R_index_intermediate_joint") == 0.0)
    assert _right_above_head(robot, result.motion) >= 0.5


def test_vlm_only_starts_from_a_t_pose_on_the_retargeted_legs(robot, side_raise, tmp_path):
    text = "a person holds both arms out to the sides"
    result = edit_motion(
        side_raise.motion, text=text, robot=robot, out_dir=tmp_path, retarget=side_raise, mode="vlm-only"
    )
    t_pose = robot.t_pose_joint_pos()
    arms = _cols(robot, "left_arm", "right_arm", "waist")
    assert np.allclose(result.motion.joint_pos[:, arms], t_pose[arms])  # judged right at once: no edit
    assert result.report["success"] and not result.report["adjusted"]
    assert np.array_equal(result.motion.root_pos, side_raise.motion.root_pos)
    legs = _cols(robot, "legs")
    assert np.array_equal(result.motion.joint_pos[:, legs], side_raise.motion.joint_pos[:, legs])
    edited = edit_motion(
        side_raise.motion,
        text="a person raises the right hand above the head",
        robot=robot,
        out_dir=tmp_path / "b",
        retarget=side_raise,
        mode="vlm-only",
    )
    assert edited.report["adjusted"] and _right_above_head(robot, edited.motion) >= 0.5


def test_bad_options_are_named(robot, side_raise, tmp_path):
    with pytest.raises(UnknownNameError, match="editing mode 'vlm'"):
        edit_motion(side_raise.motion, text=TEXT, robot=robot, out_dir=tmp_path, mode="vlm")
    with pytest.raises(UnknownNameError, match="primitives 'free'"):
        edit_motion(side_raise.motion, text=TEXT, robot=robot, out_dir=tmp_path, primitives="free")
