"""Answers validate with exactly the paper's keys; numbers are clamped; commands parse."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from harmon.agents.commands import command_list, parse_commands
from harmon.agents.schemas import (
    AdjustAnswer,
    ClassifyAnswer,
    FingerInterval,
    HeadAnswer,
    JudgeAnswer,
    SplitAnswer,
)

FINGER = {
    "frame": [1, 2],
    "reasoning": "",
    "left_thumb_rot": "inward",
    "right_thumb_rot": "outward",
    **{f"{s}_{f}": 45 for s in ("left", "right") for f in ("thumb", "index", "middle", "ring", "pinky")},
}


def test_paper_keys_are_the_fields():
    assert set(SplitAnswer.model_fields) == {"head_motion", "hand_motion", "body_motion"}
    assert set(ClassifyAnswer.model_fields) == {"reasoning", "judge"}
    assert set(JudgeAnswer.model_fields) == {"robot_motion", "reasoning", "success", "suggestion"}
    assert set(FingerInterval.model_fields) == set(FINGER)
    head = HeadAnswer.model_validate([{"keyframe": 3, "reasoning": "", "head_pitch": 1, "head_yaw": 2, "head_roll": 3}])
    assert set(head.root[0].model_dump()) == {"keyframe", "reasoning", "head_pitch", "head_yaw", "head_roll"}


def test_numbers_are_clamped_to_their_documented_ranges():
    head = HeadAnswer.model_validate(
        [{"keyframe": 250.4, "reasoning": "", "head_pitch": 30, "head_yaw": -100, "head_roll": -25}],
        context={"num_frames": 120},
    ).root[0]
    assert (head.keyframe, head.head_pitch, head.head_yaw, head.head_roll) == (119, 20.0, -70.0, -20.0)
    fingers = FingerInterval.model_validate(
        {**FINGER, "frame": [7, 8], "right_index": 140, "left_ring": -5}, context={"num_sampled": 4}
    )
    assert fingers.frame == (2, 3) and fingers.right_index == 90.0 and fingers.left_ring == 0.0
    flexible = AdjustAnswer.model_validate(
        [{"frame": 9, "movement": {"left_wrist": "move_up:0.8", "right_wrist": "move_toward_head:0.1;move_left:-1"}}],
        context={"num_sampled": 4, "primitives": "flexible"},
    ).root[0]
    assert flexible.frame == 3
    assert (
        flexible.movement.left_wrist == "move_up:0.3"
        and flexible.movement.right_wrist == "move_toward_head:0.1;move_left:0"
    )


def test_missing_keys_wrong_words_and_unknown_commands_are_errors():
    with pytest.raises(ValidationError):
        SplitAnswer.model_validate({"head_motion": "a person nods", "body_motion": "x"})
    with pytest.raises(ValidationError):
        FingerInterval.model_validate({**FINGER, "left_thumb_rot": "sideways"})
    with pytest.raises(ValidationError):
        FingerInterval.model_validate({**FINGER, "frame": 1})
    with pytest.raises(ValidationError, match="unknown command 'move_diagonally'"):
        AdjustAnswer.model_validate(
            [{"frame": 0, "movement": {"left_wrist": "move_diagonally", "right_wrist": "no_change"}}]
        )
    with pytest.raises(ValidationError):
        JudgeAnswer.model_validate({"robot_motion": "", "reasoning": "", "suggestion": ""})


def test_fixed_primitive_distances_and_chains():
    cmds = parse_commands("move_up;move_left; move_forward;move_toward_chest")
    assert [(c.name, c.distance) for c in cmds] == [
        ("move_up", 0.20),
        ("move_left", 0.20),
        ("move_forward", 0.10),
        ("move_toward_chest", 0.15),
    ]
    assert parse_commands("move_up:0.05")[0].distance == 0.20  # fixed mode keeps the paper's distance
    assert parse_commands("Move-Up: 12 cm", "flexible")[0].distance == pytest.approx(0.12)
    assert [c.name for c in parse_commands("no_change;")] == ["no_change"]
    assert "move_backward: move the wrist backward, toward the robot's back by 10 cm" in command_list("fixed")
    assert "move_up:D" in command_list("flexible")
