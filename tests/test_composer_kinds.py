"""Every kind the composer knows has one record, with phrases that can fire and a behaviour that draws it."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from harmon.errors import UnknownNameError
from harmon.motion.generators.composer import plan_motion
from harmon.motion.generators.composer.kinds import KINDS, kind_of
from harmon.motion.generators.composer.kinds.record import Kind, Phrase
from harmon.motion.generators.composer.plan import Action, MotionPlan
from harmon.motion.generators.composer.synth.behaviour import Behaviour
from harmon.motion.generators.composer.synth.head import HeadBehaviour
from harmon.motion.generators.composer.synthesis import synthesize

BODY = [k for k in KINDS.values() if k.family in ("travel", "legs", "body", "arms")]
HEAD = [k for k in KINDS.values() if k.family == "head"]
HANDS = [k for k in KINDS.values() if k.family == "hand"]
FIXED = frozenset("weak direction style scale speed cue show target stepping lateral stance angle_abs".split())


def _said(phrase: Phrase) -> str:
    """The words of a phrase, the first alternative of each: "raise|lift arm|hand" -> "raise arm"."""
    return " ".join("head" if e.startswith("@") else e.split("|")[0] for e in phrase.words.split())


@pytest.mark.parametrize("kind", BODY, ids=lambda k: k.name)
def test_every_body_kind_has_a_behaviour_that_draws_it(kind: Kind) -> None:
    assert isinstance(kind.behaviour, Behaviour)
    action = Action(kind=kind.name, start=0.4, end=3.4, side=kind.side if kind.sided else None)
    plan = MotionPlan(text=kind.name, duration=4.0, actions=(kind.behaviour.resolve(action, 3.0),))
    joints = synthesize(plan, 30.0, 0)
    assert joints.shape == (121, 22, 3) and np.all(np.isfinite(joints))
    if not (kind.still or kind.returns_from == "held"):  # standing still and lowering the arms add nothing
        rest = synthesize(MotionPlan(text="", duration=4.0, actions=(Action(kind="stand", start=0.4, end=3.4),)))
        assert np.abs(joints - rest).max() > 0.02, "the behaviour moves no joint by 2 cm"


@pytest.mark.parametrize("kind", HEAD, ids=lambda k: k.name)
def test_every_head_cue_has_a_behaviour(kind: Kind) -> None:
    assert isinstance(kind.behaviour, HeadBehaviour)
    (cue,) = plan_motion(f"a person {_said(kind.phrases[0])}").head
    assert cue.kind == kind.cue and cue.end > cue.start


def test_every_finger_gesture_is_one_the_editing_stage_poses() -> None:
    from harmon.agents.offline.fingers import GESTURE_POSES
    from harmon.cues import GESTURES, HEAD_CUES

    assert {k.cue for k in HANDS} == set(GESTURES) == set(GESTURE_POSES)
    assert {k.cue for k in HEAD} == set(HEAD_CUES)
    cues = {p.fixed["cue"] for k in KINDS.values() for p in k.phrases if "cue" in p.fixed}
    assert cues <= {k.cue for k in HANDS}


@pytest.mark.parametrize("kind", [k for k in KINDS.values() if k.phrases], ids=lambda k: k.name)
def test_each_phrase_said_alone_gives_its_kind(kind: Kind) -> None:
    for phrase in kind.phrases:
        if phrase.fixed.get("weak") or phrase.voice == "passive":
            continue
        plan = plan_motion(f"a person {_said(phrase)}")
        named = list(plan.kinds()) + [f"head:{c.kind}" for c in plan.head] + [f"hand:{c.gesture}" for c in plan.hands]
        assert kind.name in named or (kind.path == "turn" and "walk" in named), (phrase.words, named)


def test_no_phrase_is_shadowed_by_another_of_its_length() -> None:
    """Two phrases of one length that can match the same words would leave one of them dead (or the
    record order deciding); only an active-only and a passive-only phrase may share words."""
    phrases = [(k, p) for k in KINDS.values() for p in k.phrases]
    for (ka, a), (kb, b) in itertools.combinations(phrases, 2):
        if len(a.elements) != len(b.elements):
            continue
        if a.voice is not None and b.voice is not None and a.voice != b.voice:
            continue
        shared = [x & y for x, y in zip(a.elements, b.elements, strict=True)]
        assert not all(shared), f"{ka.name} {a.words!r} and {kb.name} {b.words!r} both match {shared}"


def test_records_are_consistent() -> None:
    for kind in KINDS.values():
        for phrase in kind.phrases:
            assert set(phrase.fixed) <= FIXED, (kind.name, phrase.fixed)
        if kind.side is not None:
            assert kind.sided, kind.name
        assert kind.direction is None or kind.direction in kind.directions or kind.resolve is not None
    assert kind_of("walk").path == "gait" and kind_of("turn").path == "turn"
    with pytest.raises(UnknownNameError, match="motion kind 'moonwalk'"):
        kind_of("moonwalk")
