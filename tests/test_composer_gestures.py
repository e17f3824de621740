"""Arm gestures use the named hand and put it where the words say (body frame, metres)."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.skeleton import INDEX
from tests.composer_geometry import body, episodes, motion, reversals


def above(j, wrist: str, joint: str, margin: float = 0.0) -> np.ndarray:
    return j[:, INDEX[wrist], 2] > j[:, INDEX[joint], 2] + margin


@pytest.mark.parametrize(
    ("text", "moving", "still"),
    [("the robot lifts its left hand and waves", "l", "r"), ("someone waves goodbye with the right arm", "r", "l")],
)
def test_wave_swings_the_named_hand_side_to_side_above_the_shoulder(text, moving, still):
    j, _ = motion(text)
    up = above(j, f"{moving}_wrist", f"{moving}_shoulder", 0.1)
    assert up.sum() / 30.0 > 1.5  # [s] hand held up
    y = body(j, f"{moving}_wrist")[up, 1]
    assert reversals(y, 0.12) >= 3  # side-to-side swings of 12 cm and more
    assert not above(j, f"{still}_wrist", f"{still}_shoulder").any()


def test_raising_both_arms_puts_both_hands_over_the_head():
    j, _ = motion("a man lifts both arms up high")
    both = above(j, "l_wrist", "head", 0.2) & above(j, "r_wrist", "head", 0.2)
    assert both.sum() / 30.0 > 1.0


@pytest.mark.parametrize(
    "text", ["a person lifts both hands above the head", "someone raises both hands over their head"]
)
def test_hands_raised_above_the_head_are_the_hands_not_the_head(text):
    j, plan = motion(text)
    both = above(j, "l_wrist", "head", 0.1) & above(j, "r_wrist", "head", 0.1)
    assert both.sum() / 30.0 > 1.0
    assert not plan["head"], f"read as a head cue: {plan['head']}"


def test_raising_one_hand_leaves_the_other_down():
    j, _ = motion("she puts her right hand up above her head")
    assert above(j, "r_wrist", "head", 0.2).sum() / 30.0 > 1.0
    assert not above(j, "l_wrist", "l_shoulder").any()


def test_arm_raised_to_the_side_is_fully_extended_sideways():
    j, _ = motion("the person raises the left arm sideways")
    y = body(j, "l_wrist")[:, 1]
    held = y > 0.6
    assert held.sum() / 30.0 > 1.0
    z = j[held, INDEX["l_wrist"], 2] - j[held, INDEX["l_shoulder"], 2]
    assert abs(np.median(z)) < 0.1  # held at shoulder height


def test_pointing_forward_extends_the_arm_in_front():
    j, _ = motion("someone points straight ahead with the right hand")
    x = body(j, "r_wrist")[:, 0]
    assert (x > 0.45).sum() / 30.0 > 1.0
    assert body(j, "l_wrist")[:, 0].max() < 0.25


def test_punch_reaches_forward_with_the_named_fist():
    j, _ = motion("a boxer throws a punch with the left fist")
    assert body(j, "l_wrist")[:, 0].max() > 0.5
    assert body(j, "r_wrist")[:, 0].max() < 0.35


def test_clapping_brings_the_hands_together_the_said_number_of_times():
    j, _ = motion("a person claps five times")
    gap = np.linalg.norm(j[:, INDEX["l_wrist"]] - j[:, INDEX["r_wrist"]], axis=1)
    assert episodes(gap < 0.08) == 5
    assert gap[int(0.6 * 30) : int(2.5 * 30)].max() > 0.3  # hands open wide between claps


@pytest.mark.parametrize(
    ("text", "target", "hands"),
    [
        ("a person touches the top of the head with the right hand", "head", ("r",)),
        ("the robot hides its face behind both hands", "head", ("l", "r")),
        ("someone puts the hands on the hips", "pelvis", ("l", "r")),
    ],
)
def test_hands_go_to_the_body_part(text, target, hands):
    j, _plan = motion(text)
    for h in hands:
        dist = np.linalg.norm(j[:, INDEX[f"{h}_wrist"]] - j[:, INDEX[target]], axis=1)
        assert (dist < 0.25).sum() / 30.0 > 1.0, (h, dist.min())
    others = {"l", "r"} - set(hands)
    for h in others:
        assert np.linalg.norm(j[:, INDEX[f"{h}_wrist"]] - j[:, INDEX[target]], axis=1).min() > 0.3


def test_crossed_arms_put_each_hand_on_the_other_side():
    j, _ = motion("a person crosses the arms")
    held = slice(45, 75)
    assert np.all(body(j, "l_wrist")[held, 1] < 0.0)
    assert np.all(body(j, "r_wrist")[held, 1] > 0.0)


def test_salute_brings_the_right_hand_to_the_forehead():
    j, _ = motion("the soldier salutes")
    dist = np.linalg.norm(j[:, INDEX["r_wrist"]] - j[:, INDEX["head"]], axis=1)
    assert (dist < 0.2).sum() / 30.0 > 0.5


def test_throw_winds_up_behind_then_releases_in_front():
    j, _ = motion("a person throws a ball with the right hand")
    x = body(j, "r_wrist")[:, 0]
    back, front = int(np.argmin(x)), int(np.argmax(x))
    assert x[back] < -0.1 and x[front] > 0.35 and back < front  # anticipation first


def test_gestures_return_to_rest():
    j, _ = motion("a person waves")
    assert np.linalg.norm(j[-1] - j[0], axis=1).max() < 0.06
