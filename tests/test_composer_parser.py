"""Descriptions in many wordings become the same plan entries; nothing makes the parser fail."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from harmon.motion.generators.composer import plan_motion
from harmon.motion.generators.composer.kinds import KINDS


def body(text: str):
    return [a for a in plan_motion(text).actions]


def one(text: str):
    actions = body(text)
    assert len(actions) == 1, [a.kind for a in actions]
    return actions[0]


@pytest.mark.parametrize(
    "text",
    [
        "a person walks forward",
        "Someone is walking ahead.",
        "the robot walked straight on",
        "A man strolls forwards slowly",
        "human goes forward",
    ],
)
def test_walking_forward_in_other_words(text):
    a = one(text)
    assert a.kind == "walk" and a.direction == "forward"


@pytest.mark.parametrize(
    ("text", "side", "count"),
    [
        ("the robot waves three times with its left hand", "left", 3),
        ("Someone waved twice using the right arm", "right", 2),
        ("a woman is waving both hands", "both", None),
        ("with her left hand she waves", "left", None),
    ],
)
def test_wave_side_and_count(text, side, count):
    a = one(text)
    assert a.kind == "wave" and a.side == side
    if count is not None:
        assert a.count == count


@pytest.mark.parametrize(
    ("text", "angle"),
    [
        ("a person turns around", 180.0),
        ("someone turns left", 90.0),
        ("the robot turns 45 degrees to the right", -45.0),
        ("a man spins around twice", 720.0),
        ("a person makes a quarter turn clockwise", -90.0),
    ],
)
def test_turn_angles_are_signed_left_positive(text, angle):
    a = one(text)
    assert a.kind == "turn" and a.angle == pytest.approx(angle)


def test_numbers_written_as_words_and_units():
    assert one("a person walks five meters forward").distance == pytest.approx(5.0)
    assert one("someone takes seven steps backwards").steps == 7
    assert one("a man claps four times").count == 4
    assert one("a person jumps three times").count == 3
    assert one("someone walks 2.5 m forward").distance == pytest.approx(2.5)


def test_left_is_a_side_for_limbs_and_a_direction_for_travel():
    kick = one("a person kicks with his left leg")
    assert (kick.kind, kick.side) == ("kick", "left")
    step = one("the robot steps sideways to the left")
    assert (step.kind, step.direction) == ("walk", "left")
    point = one("someone points to the left with the right hand")
    assert (point.kind, point.side, point.direction) == ("point", "right", "left")
    lift = one("a person stands on the left leg")
    assert (lift.kind, lift.side) == ("lift_leg", "right")  # the right leg is the one lifted


def test_sequence_words_order_the_timeline():
    for text in (
        "a person walks forward and then turns right",
        "a person walks forward, after that turns right",
        "a person walks forward before turning right",
        "a person turns right after walking forward",
    ):
        kinds = [a.kind for a in body(text)]
        assert kinds == ["walk", "turn"], text
        walk, turn = body(text)
        assert walk.end <= turn.start


def test_while_runs_actions_at_the_same_time_on_separate_tracks():
    for text in ("a person waves with the right hand while walking forward", "While walking forward, someone waves."):
        acts = {a.kind: a for a in body(text)}
        assert set(acts) == {"walk", "wave"}
        assert acts["walk"].track != acts["wave"].track
        assert acts["wave"].start < acts["walk"].end and acts["walk"].start < acts["wave"].end


def test_head_and_finger_words_are_kept_for_the_editing_stage():
    plan = plan_motion("a person nods twice, then looks to the right and gives a thumbs up with the left hand")
    nod, look = plan.head
    assert (nod.kind, nod.count) == ("nod", 2)
    assert (look.kind, look.direction) == ("look", "right") and look.yaw < 0
    assert look.start >= nod.end - 1e-6
    (thumb,) = [c for c in plan.hands if c.gesture == "thumbs_up"]
    assert thumb.side == "left" and thumb.end - thumb.start >= 1.0


@pytest.mark.parametrize(
    ("text", "gesture"),
    [
        ("someone makes a fist with the right hand", "fist"),
        ("a man shows the peace sign", "v_sign"),
        ("a person gives the ok sign", "ok"),
        ("she points forward", "point"),
        ("the robot punches forward", "fist"),
    ],
)
def test_finger_gestures(text, gesture):
    assert gesture in [c.gesture for c in plan_motion(text).hands]


def test_unknown_words_are_recorded_and_gibberish_gives_an_idle_plan():
    plan = plan_motion("a person juggles flaming torches while wearing a sombrero")
    assert "juggle" in [a.kind for a in plan.actions]
    assert any("sombrero" in p for p in plan.unparsed)
    idle = plan_motion("qwerty zxcvb florp")
    assert idle.idle and [a.kind for a in idle.actions] == ["idle"]
    assert "qwerty zxcvb florp" in idle.unparsed
    assert "idle" in idle.notes[0]


def test_negated_actions_are_not_performed():
    kinds = [a.kind for a in body("a person stands still without moving the arms and does not wave")]
    assert "wave" not in kinds


def test_natural_length_is_a_few_seconds():
    for text in ("a person walks forward", "a person waves", "a person bows", "a person squats", "a person jumps"):
        assert 2.0 <= plan_motion(text).duration <= 8.0, text


_WORDS = sorted(
    {
        w
        for k in KINDS.values()
        for p in k.phrases
        for e in p.words.split()
        for w in e.split("|")
        if not w.startswith("@")
    }
)
_GLUE = [
    "and",
    "then",
    "while",
    "left",
    "right",
    "both",
    "hands",
    "3",
    "twice",
    "degrees",
    ",",
    ".",
    "after",
    "not",
    "slowly",
    "to the",
    "steps",
    "meters",
]


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    words=st.lists(st.sampled_from(_WORDS + _GLUE) | st.text(max_size=12), max_size=25),
    duration=st.none() | st.floats(min_value=0.05, max_value=40.0),
)
def test_parser_never_fails_and_plans_are_json(words, duration):
    plan = plan_motion(" ".join(words), duration)
    json.dumps(plan.to_dict())
    assert plan.duration > 0
    if duration is not None:
        assert plan.duration == pytest.approx(duration)
    for a in plan.actions:
        assert 0.0 <= a.start <= a.end <= plan.duration + 1e-6


def test_a_clause_of_modifiers_reuses_the_previous_verb():
    kicks = body("someone kicks with the left leg and then with the right leg")
    assert [(a.kind, a.side) for a in kicks] == [("kick", "left"), ("kick", "right")]
    walks = body("a person walks forward and backward")
    assert [(a.kind, a.direction) for a in walks] == [("walk", "forward"), ("walk", "backward")]
    both = one("a person waves with the left and the right hand")
    assert (both.kind, both.side) == ("wave", "both")


def test_phrases_that_an_earlier_phrase_used_to_shadow_now_fire():
    side = one("a person sidesteps")
    assert (side.kind, side.direction) == ("walk", "left")  # sideways, not two steps forward
    assert one("a man totters").kind == "stumble"
    assert one("a person paces").kind == "walk"
    lift = one("a person stands on one leg")  # "one" is read as the number 1
    assert (lift.kind, lift.style) == ("lift_leg", "one_leg")


def test_plural_words_keep_their_stem():
    from harmon.motion.generators.composer.text import tokenize

    assert [t.lemma for t in tokenize("toes bites ones touches boxes")] == ["toe", "bite", "one", "touch", "box"]
    bend = one("a person touches his toes")
    assert (bend.kind, bend.scale) == ("bend", pytest.approx(1.25))
    assert plan_motion("a person touches his toes").unparsed == ()
    assert one("someone bites an apple").kind == "drink"


def test_a_phrase_scale_is_applied_once():
    assert one("someone touches the toe").scale == pytest.approx(1.25)  # not 1.25 ** 2
    assert one("someone touches the toe slightly").scale == pytest.approx(1.25 * 0.65)


@pytest.mark.parametrize("text", ["a person touches", "a person", "someone does it", "qwerty", "the robot is there"])
def test_a_description_with_nothing_understood_says_what_was_not_understood(text):
    plan = plan_motion(text)
    assert plan.idle and plan.unparsed, plan
    assert " ".join(plan.unparsed) in text
