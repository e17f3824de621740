"""The body contacts a description asks for become contact cues on the plan's timeline."""

from __future__ import annotations

import pytest

from harmon.motion.generators import get_generator


def _contacts(text: str) -> dict[str, tuple[float, float]]:
    cues = get_generator("composer").generate(text, seed=0).cues
    assert cues is not None
    return {c.key: (c.start, c.end) for c in cues.contacts}


def test_a_clap_lets_the_hands_touch_while_it_lasts():
    contacts = _contacts("a person claps three times")
    assert set(contacts) == {"left_hand/right_hand"}
    start, end = contacts["left_hand/right_hand"]
    assert 0.0 <= start < end and end - start > 1.0  # [s] three claps


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "a person puts both hands on the hips",
            {"left_hand/pelvis", "pelvis/right_hand", "left_hand/left_leg", "right_hand/right_leg"},
        ),
        ("someone covers the face with both hands", {"head/left_hand", "head/right_hand", "left_hand/right_hand"}),
        ("a person touches the head with the right hand", {"head/right_hand"}),
    ],
)
def test_a_hand_on_a_body_part_lets_that_hand_touch_it(text, expected):
    assert set(_contacts(text)) == expected


def test_a_wave_asks_for_no_contact():
    assert _contacts("a person waves with the right hand") == {}
