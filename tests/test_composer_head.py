"""Head cues are timed in the plan for the editing stage and already shown by the neck."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.skeleton import INDEX
from tests.composer_geometry import head_pitch, heading, motion, reversals


def test_nodding_pitches_the_head_relative_to_the_torso():
    j, plan = motion("the robot nods its head three times")
    (cue,) = plan["head"]
    assert (cue["kind"], cue["count"]) == ("nod", 3)
    window = slice(int(cue["start"] * 30), int(cue["end"] * 30) + 1)
    pitch = head_pitch(j)[window]
    assert reversals(pitch, 8.0) >= 4  # down-up three times
    assert abs(head_pitch(j)[-1]) < 5.0  # back to level (idle drift only)


@pytest.mark.parametrize(
    ("text", "direction", "sign"),
    [("someone glances to the left", "left", 1.0), ("a person looks over to the right side", "right", -1.0)],
)
def test_looking_sideways_records_the_yaw_and_turns_the_head(text, direction, sign):
    j, plan = motion(text)
    (cue,) = plan["head"]
    assert cue["direction"] == direction and np.sign(cue["yaw"]) == sign and abs(cue["yaw"]) >= 40
    assert cue["end"] - cue["start"] >= 1.5
    face = j[:, INDEX["head"]] - j[:, INDEX["neck"]]
    lateral = face[:, 1] - face[0, 1]
    assert np.abs(lateral).max() < 0.01  # [m] a head joint cannot show yaw: no false tilt
    assert abs(heading(j)[-1]) < 5.0  # the body keeps facing forward


def test_head_cues_run_with_the_body_action_they_accompany():
    _, plan = motion("a person waves with the right hand and shakes the head")
    (wave,) = plan["actions"]
    (shake,) = plan["head"]
    assert shake["kind"] == "shake" and shake["yaw"] == 30.0
    assert wave["start"] <= shake["start"] < wave["end"]


def test_tilt_and_look_up_peaks_use_the_editing_convention():
    _, plan = motion("she tilts her head to the left, then looks up")
    tilt, up = plan["head"]
    assert tilt["roll"] < 0 and up["pitch"] < 0  # roll + right, pitch + down
    assert up["start"] >= tilt["end"] - 1e-6
