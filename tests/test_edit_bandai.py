"""Offline editing of real motion capture (Bandai clips): the arms end up where the words say."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.edit import edit_motion
from harmon.evaluate.contract import check_contract
from harmon.motion import load_motion
from harmon.retarget import retarget


def _clip(shared_data, robot, label):
    paths = sorted((shared_data / "bandai").glob(f"*_{label}_normal_*.bvh"))
    if not paths:
        pytest.skip(f"no Bandai clip {label}")
    return retarget(load_motion(paths[0]), robot)


def _seconds_there(robot, motion, side, place) -> float:
    """[s] how long the hand is above the head ("above") or within 25 cm of it ("near")."""
    kp = robot.spec.keypoints
    pos, _ = robot.motion_frames(motion, [kp["head"], kp[f"{side}_hand"]])
    head, hand = pos[:, 0], pos[:, 1]
    there = hand[:, 2] > head[:, 2] if place == "above" else np.linalg.norm(hand - head, axis=1) < 0.25
    return float(there.sum() / motion.fps)


@pytest.mark.parametrize(
    ("label", "text", "hands", "place"),
    [
        ("raise-up-right-hand", "a person raises the right hand above the head", ("right",), "above"),
        ("raise-up-both-hands", "a person covers the face with both hands", ("left", "right"), "near"),
    ],
)
def test_edited_hands_reach_the_described_place(shared_data, robot, tmp_path, label, text, hands, place):
    result = _clip(shared_data, robot, label)
    edited = edit_motion(result.motion, text=text, robot=robot, out_dir=tmp_path, retarget=result)
    for side in hands:
        before = _seconds_there(robot, result.motion, side, place)
        after = _seconds_there(robot, edited.motion, side, place)
        assert after >= 0.5 and after > before, (side, before, after)
    assert edited.report["adjusted"] and edited.report["success"]
    assert check_contract(edited.motion, robot).passed
