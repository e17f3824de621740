"""Real motion capture retargeted onto the GR1: quality on every clip, and meaning survives."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from harmon.motion import load_motion
from harmon.retarget import retarget
from harmon.robots import load_robot

BANDAI = [
    "bow",
    "bye",
    "byebye",
    "call",
    "dash",
    "guide",
    "kick",
    "punch",
    "respond",
    "run",
    "slash",
    "walk-back",
    "walk-left",
    "walk-right",
    "walk",
    "raise-up-both-hands",
    "raise-up-left-hand",
    "raise-up-right-hand",
    "walk-turn-left",
    "walk-turn-right",
    "wave-both-hands",
    "wave-left-hand",
    "wave-right-hand",
]
HML = ["012314_joints.npy", "012314_vecs.npy", "000612_vecs.npy"]


@cache
def _retargeted(path: str):
    return retarget(load_motion(path), load_robot("gr1t1"))


def _clip(shared_data, label: str) -> str:
    matches = sorted((shared_data / "bandai").glob(f"dataset-*_{label}_normal_*.bvh"))
    assert matches, f"no Bandai clip labelled {label}"
    return str(matches[0])


def _all_clips(shared_data) -> list[str]:
    return [_clip(shared_data, c) for c in BANDAI] + [str(shared_data / "humanml3d" / h) for h in HML]


def _frames(motion, names):
    robot = load_robot(motion.robot)
    pos, rot = robot.motion_frames(motion, names)
    return pos, rot


def _yaw_deg(motion) -> np.ndarray:
    w, x, y, z = motion.root_quat.T
    return np.degrees(np.unwrap(np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))))


def test_every_clip_retargets_within_limits_and_under_4cm(shared_data):
    robot = load_robot("gr1t1")
    table = []
    for path in _all_clips(shared_data):
        result = _retargeted(path)
        q = robot.reorder(result.motion)
        outside = int(np.sum((q < robot.lower - 1e-6) | (q > robot.upper + 1e-6)))
        too_fast = int(np.sum(np.abs(np.diff(q, axis=0)) * result.motion.fps > robot.velocity * 1.001))
        table.append((path.rsplit("/", 1)[-1], result.report["keypoint_error"]["mean_cm"], outside, too_fast))
    bad = [row for row in table if row[1] > 4.0 or row[2] or row[3]]
    assert not bad, f"clips over 4 cm or outside limits (name, mean cm, position, velocity): {bad}"


def test_right_hand_wave_waves_the_right_hand_above_the_shoulder(shared_data):
    motion = _retargeted(_clip(shared_data, "wave-right-hand")).motion
    pos, _ = _frames(
        motion,
        [
            "right_end_effector_link",
            "right_upper_arm_pitch_link",
            "left_end_effector_link",
            "left_upper_arm_pitch_link",
        ],
    )
    right_up = pos[:, 0, 2] > pos[:, 1, 2]
    assert right_up.mean() > 0.5
    assert not (pos[:, 2, 2] > pos[:, 3, 2]).any(), "the left hand rose above its shoulder"
    lateral = pos[right_up, 0, 1]
    assert np.ptp(lateral) > 0.10, f"the raised right hand swings only {100 * np.ptp(lateral):.0f} cm"


def test_raising_the_left_hand_lifts_it_above_the_head_and_not_the_right(shared_data):
    motion = _retargeted(_clip(shared_data, "raise-up-left-hand")).motion
    pos, _ = _frames(
        motion, ["left_end_effector_link", "right_end_effector_link", "head_pitch_link", "right_upper_arm_pitch_link"]
    )
    assert (pos[:, 0, 2] - pos[:, 2, 2]).max() > 0.05  # the human lifts it 10 cm above the head
    assert (pos[:, 1, 2] < pos[:, 3, 2]).all()


@pytest.mark.parametrize("label, sign", [("walk", 1), ("walk-back", -1)])
def test_walking_forward_and_backward_keep_their_direction(shared_data, label, sign):
    motion = _retargeted(_clip(shared_data, label)).motion
    assert sign * motion.root_pos[-1, 0] > 0.8
    assert abs(_yaw_deg(motion)[-1]) < 30


@pytest.mark.parametrize("label, sign", [("walk-turn-left", 1), ("walk-turn-right", -1)])
def test_turning_walks_turn_the_heading_the_right_way(shared_data, label, sign):
    motion = _retargeted(_clip(shared_data, label)).motion
    assert sign * _yaw_deg(motion)[-1] > 60


def test_bow_pitches_the_torso_forward(shared_data):
    motion = _retargeted(_clip(shared_data, "bow")).motion
    _, rot = _frames(motion, ["torso_link"])
    up = rot[:, 0, :, 2]
    pitch = np.degrees(np.arctan2(up[:, 0], up[:, 2]))
    assert pitch.max() > 25


def test_captured_walks_plant_their_feet(shared_data):
    """Soles within 5 mm of the floor moved faster than 0.3 m/s on 31 % of such frames of the walk
    (heel strikes and toe-offs the ankle-only contact test missed, toes scraping in swing)."""
    from harmon.quality import assess

    shares = {}
    for label in ("walk", "walk-turn-left", "kick"):
        result = _retargeted(_clip(shared_data, label))
        feet = assess(result.motion, robot=load_robot("gr1t1"), targets=result.targets, collisions=False).metrics[
            "feet"
        ]
        shares[label] = round(feet["sliding_share"], 3)
    assert max(shares.values()) <= 0.05, shares
    assert np.mean(list(shares.values())) <= 0.03, shares
