"""A hand the editing stage curls stays off the thigh: where the curled fingers would reach into it,
the arm is solved again with the fingers locked as curled, and the fingers keep their curl."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.edit.compose import with_joints
from harmon.edit.fingers import finger_joints
from harmon.quality import assess
from harmon.retarget.curled_hands import curled_pose, hand_contacts
from harmon.retarget.retarget import get_retargeter

TEXT = "a person makes a fist with the right hand"


@pytest.fixture(scope="module")
def fist(robot, tmp_path_factory):
    from harmon.edit import edit_motion
    from harmon.motion.generators import get_generator
    from harmon.retarget import retarget

    generated = get_generator("composer").generate(TEXT, seed=0)
    result = retarget(generated.human, robot, contacts=generated.cues.contacts)
    out = tmp_path_factory.mktemp("fist")
    edited = edit_motion(result.motion, text=TEXT, out_dir=out, retarget=result, robot=robot, cues=generated.cues)
    return generated.human, result, edited


def _fingers_on(robot, body, dressed):
    """``body`` with the head and finger joints of ``dressed``: the fist without the arm solved again."""
    q = robot.reorder(body).copy()
    cols = np.r_[robot.indices(finger_joints(robot)), robot.group_indices("head")]
    q[:, cols] = robot.reorder(dressed)[:, cols]
    return with_joints(body, robot, q)


def test_the_fist_stays_off_the_thigh(robot, fist):
    human, result, edited = fist
    touching = result.targets.touching
    curled_as_solved = _fingers_on(robot, result.motion, edited.motion)
    assert hand_contacts(robot, curled_as_solved, touching).sum() >= 5  # the curl alone reaches into the thigh
    before = assess(curled_as_solved, human, robot=robot, touching=touching).metrics["collision"]
    assert any("thigh" in pair for pair in before["pairs"]), before
    after = assess(edited.motion, human, robot=robot, touching=touching).metrics["collision"]
    assert after["frames"] == 0, after
    assert not hand_contacts(robot, edited.motion, touching).any()
    assert edited.report["curled_hands"]["frames_met"] >= 5


def test_the_fingers_keep_their_curl_and_the_wrist_its_place(robot, fist):
    _, result, edited = fist
    cols = robot.indices([n for n in finger_joints(robot) if n.startswith("R_")])
    assert np.abs(robot.reorder(edited.motion)[:, cols]).max() > 1.0  # [rad] the fist is closed
    frame = robot.spec.retarget_frames["r_wrist"]
    before, _ = robot.motion_frames(result.motion, [frame])
    after, _ = robot.motion_frames(edited.motion, [frame])
    moved = 100 * np.linalg.norm(after - before, axis=-1)[:, 0]  # [cm]
    assert moved.max() < 2.0 and moved.mean() < 0.2, (moved.max(), moved.mean())


def test_the_curled_pose_holds_each_finger_as_curled_as_it_gets(robot, fist):
    _, result, edited = fist
    frames = np.ones(edited.motion.num_frames, dtype=bool)
    q = curled_pose(robot, get_retargeter(robot, result.config), edited.motion, frames)
    joint_pos = robot.reorder(edited.motion)
    for name in finger_joints(robot):
        column = joint_pos[:, robot.index(name)]
        assert q[7 + robot.index(name)] == pytest.approx(column[np.argmax(np.abs(column))])
