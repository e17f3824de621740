"""A floating human is put on the floor; a jump's short flight is kept."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from harmon.evaluate.contract import check_contract
from harmon.kinematics import MotionKinematics
from harmon.retarget import IkConfig, retarget
from harmon.retarget.grounding import floating_correction
from tests.edit_humans import standing_human

FPS = 30.0
CONFIG = IkConfig()


def _bump(frames: int, start: int, end: int, height: float) -> np.ndarray:
    out = np.zeros(frames)
    out[start:end] = height
    return out


def test_a_short_flight_is_kept_and_a_long_hover_comes_down():
    jump = _bump(90, 30, 30 + int(0.8 * CONFIG.max_flight * FPS), 0.25)
    assert not floating_correction(jump, FPS, CONFIG).any()
    hover = _bump(90, 20, 70, 0.25)
    lowered = floating_correction(hover, FPS, CONFIG)
    assert np.allclose(lowered[20:70], 0.25)  # the lower foot stands again
    assert lowered[0] == 0.0 and lowered[-1] == 0.0
    assert np.max(np.abs(np.diff(lowered))) < 0.25 / 2  # blended in and out, not a jump
    low = _bump(90, 10, 80, 0.5 * CONFIG.airborne_height)
    assert not floating_correction(low, FPS, CONFIG).any()  # feet near the floor are no flight
    # a longer flight allowed keeps the 1.7 s hover as it is
    assert not floating_correction(hover, FPS, IkConfig(max_flight=2.0)).any()


@pytest.fixture(scope="module")
def hovering(robot):
    human = standing_human(robot, frames=90, fps=FPS)
    lift = _bump(90, 25, 70, 0.20)  # the whole body 20 cm up for 1.5 s
    joints = human.joints + lift[:, None, None] * np.array([0.0, 0.0, 1.0])
    return retarget(replace(human, joints=joints), robot)


def test_a_hovering_human_gives_a_robot_standing_on_the_floor(robot, hovering):
    contract = check_contract(hovering.motion, robot)
    assert contract.passed, contract.summary()
    soles = MotionKinematics.of(hovering.motion, robot).sole_height
    assert np.all(soles.min(axis=1) < 0.01)  # [m] a sole on the floor on every frame
    pelvis = hovering.motion.root_pos[:, 2]
    assert abs(pelvis[50] - pelvis[5]) < 0.02  # [m] the hover does not lift the pelvis


def test_the_report_says_what_was_lowered(hovering):
    floating = hovering.report["floating"]
    assert floating["max_cm"] == pytest.approx(20.0, abs=1.5)
    assert 1.4 <= floating["seconds"] <= 2.0
    assert "lowered by up to" in hovering.notes[0]
