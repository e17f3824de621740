"""Whole-body actions: squats drop the pelvis, jumps leave the floor, kicks use the named leg, bows lean."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.skeleton import INDEX
from tests.composer_geometry import body, episodes, motion, torso_pitch, travel


def pelvis_height(j: np.ndarray) -> np.ndarray:
    return j[:, INDEX["pelvis"], 2] - j[0, INDEX["pelvis"], 2]


def test_squatting_lowers_the_pelvis_with_the_feet_planted():
    j, _ = motion("the robot crouches down low")
    assert pelvis_height(j).min() < -0.3
    toes = j[:, [INDEX["l_foot"], INDEX["r_foot"]]]
    assert np.ptp(toes[..., :2], axis=0).max() < 0.01  # feet stay where they are
    assert abs(pelvis_height(j)[-1]) < 0.03  # and the person stands up again


def test_squat_count_is_kept():
    j, _ = motion("a woman does three squats")
    assert episodes(pelvis_height(j) < -0.2) == 3


def test_jump_leaves_the_floor_after_a_crouch():
    j, _ = motion("someone jumps up")
    z = pelvis_height(j)
    top = int(np.argmax(z))
    assert z[top] > 0.13  # a flight kept under the 0.4 s a retargeted motion may stay off the floor
    assert z[:top].min() < -0.1  # anticipation: crouch before take-off
    feet = j[:, [INDEX["l_foot"], INDEX["r_foot"]], 2]
    assert feet[top].min() > 0.1  # both feet off the floor at the top


@pytest.mark.parametrize("text", ["someone jumps up", "a person jumps three times", "a person does jumping jacks"])
def test_a_jump_pushes_off_and_lands_as_a_body_can(text):
    """The push-off brings the body to its take-off speed, the landing brakes it from its touch-down
    speed: the pelvis never falls faster than gravity, and no frame asks the legs for a jolt (before,
    the take-off speed of 1.7 m/s came in one frame: 5 g)."""
    j, _ = motion(text)
    fps = 30.0
    acc = np.diff(pelvis_height(j), n=2) * fps**2 / 9.81  # [g]
    assert acc.min() > -1.3  # (at 30 fps a frame across take-off reads a little more than g)
    assert acc.max() < 1.6


def test_jumping_forward_lands_ahead_and_hops_count():
    j, _ = motion("a person jumps forward twice")
    assert travel(j)[-1, 0] > 0.8
    z = pelvis_height(j)
    assert episodes(z > 0.1) == 2


@pytest.mark.parametrize(
    ("text", "leg"), [("a man kicks with his left foot", "l"), ("the robot does a right kick", "r")]
)
def test_kick_lifts_the_named_foot_forward_and_high(text, leg):
    j, _ = motion(text)
    other = "r" if leg == "l" else "l"
    ankle = body(j, f"{leg}_ankle")
    assert ankle[:, 0].max() > 0.5 and ankle[:, 2].max() > 0.35
    still = body(j, f"{other}_ankle")
    assert still[:, 2].max() < 0.07 and np.abs(still[:, 0]).max() < 0.1


def test_bow_leans_the_torso_and_comes_back():
    j, _ = motion("a person bows politely")
    pitch = torso_pitch(j)
    assert pitch.max() > 30.0  # [deg]
    assert abs(pitch[-1] - pitch[0]) < 3.0


def test_lean_and_side_bend_directions():
    j, _ = motion("someone leans back")
    assert torso_pitch(j).min() < -8.0
    j, _ = motion("a person bends to the left")
    side = body(j, "neck")[:, 1]
    assert side.max() > 0.12


def test_standing_on_one_leg_lifts_the_other_foot_and_shifts_the_weight():
    j, _ = motion("a person balances on the right leg")
    left = j[:, INDEX["l_ankle"], 2]
    right = j[:, INDEX["r_ankle"], 2]
    assert left.max() > 0.2 and right.max() < 0.07
    over = body(j, "r_ankle")[:, 1]  # the standing foot comes under the pelvis
    assert over.max() > -0.03


def test_lunge_steps_out_and_comes_back():
    j, _ = motion("a person lunges forward with the right leg")
    ankle = body(j, "r_ankle")[:, 0]
    assert ankle.max() > 0.5
    assert pelvis_height(j).min() < -0.15
    assert abs(ankle[-1]) < 0.1


def test_dancing_moves_the_hips_and_keeps_the_person_in_place():
    j, _ = motion("someone dances to music", duration=6.0)
    assert np.ptp(j[:, INDEX["pelvis"], 1]) > 0.05
    assert np.linalg.norm(travel(j)[-1]) < 0.3
