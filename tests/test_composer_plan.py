"""The motion plan is typed, JSON-serialisable and reads back to the same plan."""

from __future__ import annotations

import json

import pytest

from harmon.errors import InputError
from harmon.motion.generators.composer import Action, HandCue, HeadCue, MotionPlan, plan_motion


def test_plan_round_trips_through_json():
    plan = plan_motion("someone waves twice with the left hand and nods, then walks three meters forward")
    text = json.dumps(plan.to_dict())
    back = MotionPlan.from_dict(json.loads(text))
    assert back.actions == plan.actions
    assert back.head == plan.head
    assert back.hands == plan.hands
    assert back.duration == pytest.approx(plan.duration, abs=1e-3)


def test_plan_dict_names_the_schema_and_leaves_out_unset_fields():
    data = plan_motion("a person jumps").to_dict()
    assert data["schema"] == "harmon.motion_plan/1"
    (jump,) = data["actions"]
    assert jump["kind"] == "jump" and "side" not in jump and "target" not in jump
    assert jump.pop("refs") == [0]  # the phrase it realises: data["reading"][0]
    assert all(isinstance(v, int | float | str | bool) for v in jump.values())
    assert data["reading"] == [{"words": "jumps", "items": ["actions/0"], "kind": "jump"}]


def test_the_reading_accounts_for_every_phrase_and_the_plan_reads_back():
    plan = plan_motion("a person walks forward two meters, jumps in a zigzag and juggles fire without looking")
    data = plan.to_dict()
    words = {r["words"]: r for r in data["reading"]}
    assert words["walks forward 2 meters"]["items"] == ["actions/0"]
    assert words["jumps zigzag"]["items"]  # the jump is done; its path is named in a note
    assert 'not done: zigzag path ("jumps zigzag")' in data["notes"]
    assert words["fire"] == {"words": "fire", "items": [], "note": "not understood"}
    assert words["without looking"]["negated"] and words["without looking"]["items"] == []
    again = MotionPlan.from_dict(data)
    assert again.reading == plan.reading and again.actions == plan.actions


def test_malformed_plan_is_refused_with_the_reason():
    with pytest.raises(InputError, match="schema"):
        MotionPlan.from_dict({"text": "x"})
    with pytest.raises(InputError, match="unknown Action fields"):
        MotionPlan.from_dict(
            {"schema": "harmon.motion_plan/1", "text": "x", "duration": 1.0, "actions": [{"kind": "walk", "legs": 3}]}
        )


def test_entries_keep_their_parameters():
    plan = MotionPlan(
        text="t",
        duration=3.0,
        actions=(Action(kind="walk", start=0.2, end=2.5, direction="forward", distance=2.0),),
        head=(HeadCue(kind="nod", start=0.5, end=1.5, count=2, pitch=15.0),),
        hands=(HandCue(gesture="thumbs_up", side="left", start=0.5, end=2.0),),
    )
    data = plan.to_dict()
    assert data["actions"][0]["distance"] == 2.0
    assert data["head"][0]["count"] == 2
    assert data["hands"][0]["side"] == "left"
    assert plan.actions[0].duration == pytest.approx(2.3)
