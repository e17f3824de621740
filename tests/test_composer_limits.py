"""Descriptions that ask for too much give a motion within the limits, and say what was capped."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from harmon.errors import InputError
from harmon.motion.generators.composer import ComposerGenerator, plan_motion
from harmon.motion.generators.composer.limits import (
    MAX_DISTANCE,
    MAX_DURATION,
    MAX_HOLD,
    MAX_IN_A_ROW,
    MAX_REPEATS,
    MAX_STEPS,
    MAX_TEXT,
    MAX_TURN,
)


def test_the_limits_a_user_reads_in_the_readme():
    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    section = readme.split("### Limits", 1)[1].split("\n\n", 3)[2]
    values = [re.match(r"\| [^|]+ \| ([\d.]+)", row).group(1) for row in section.splitlines()[2:]]
    expected = (MAX_DURATION, MAX_TEXT, MAX_DISTANCE, MAX_STEPS, MAX_TURN, MAX_REPEATS, MAX_IN_A_ROW, MAX_HOLD)
    assert [float(v) for v in values] == [float(v) for v in expected]


@pytest.mark.parametrize(
    ("text", "field", "value", "said"),
    [
        ("a person walks 500 meters forward", "distance", 30.0, "distance capped at 30 m (500 m asked)"),
        ("a person takes 400 steps forward", "steps", 50, "steps capped at 50 (400 asked)"),
        ("a person turns 99999 degrees to the left", "angle", 1440.0, "turn capped at 1440 degrees (99999 asked)"),
        ("a person turns 99999 degrees to the right", "angle", -1440.0, "turn capped at 1440 degrees (99999 asked)"),
        ("someone spins around 12 times", "angle", 1440.0, "turn capped at 1440 degrees (4320 asked)"),
        ("a person walks in a circle 9 times", "angle", 1440.0, "turn capped at 1440 degrees (3240 asked)"),
        ("a man jumps 1000 times", "count", 10, "repetitions capped at 10 (1000 asked)"),
        ("a person raises the right hand for 500 seconds", "hold", 60.0, "hold capped at 60 s (500 s asked)"),
    ],
)
def test_each_cap_is_done_at_the_limit_and_said_in_one_line(text, field, value, said):
    plan = plan_motion(text)
    (action,) = plan.actions
    assert getattr(action, field) == pytest.approx(value)
    assert any(note.startswith(said) for note in plan.notes), plan.notes
    assert plan.duration <= MAX_DURATION


def test_repeated_head_cues_are_capped_too():
    plan = plan_motion("a person nods 50 times")
    assert plan.head[0].count == MAX_REPEATS
    assert any("repetitions capped at 10 (50 asked)" in note for note in plan.notes)


def test_a_description_asking_for_hours_of_motion_gives_at_most_a_minute():
    text = "a person waves and then " * 800
    plan = plan_motion(text)
    assert plan.duration <= MAX_DURATION
    assert plan.kinds() == ("wave",) * MAX_IN_A_ROW
    assert plan.notes[0] == "description cut at 1000 characters (it has 19200); the rest was not read"
    assert plan.notes[1].startswith(f"the same action said 42 times in a row is done {MAX_IN_A_ROW} times")
    assert plan.text == text  # the plan keeps the whole description


def test_the_issues_long_inputs_are_capped_and_short():
    plan = plan_motion("walk forward -5 meters then turn 99999 degrees")
    walk, turn = plan.actions
    assert walk.distance == pytest.approx(5.0) and abs(turn.angle) == MAX_TURN
    assert plan.duration < 25.0
    assert plan.notes == ('turn capped at 1440 degrees (99999 asked): "turn"',)


def test_too_many_different_actions_keep_the_first_minute():
    text = ", then ".join(["a person walks forward 20 meters", "runs 25 meters", "walks back 25 meters", "bows"])
    plan = plan_motion(text)
    assert plan.kinds() == ("walk", "run")
    assert plan.duration <= MAX_DURATION
    assert any(n.startswith("motion length capped at 60 s") and "the first 2 of 4 parts" in n for n in plan.notes)
    one = plan_motion("a person stands still for 60 seconds and then waves")
    assert one.duration == pytest.approx(MAX_DURATION) and one.kinds() == ("stand",)


def test_the_generator_reports_the_notes_and_refuses_a_longer_duration():
    out = ComposerGenerator().generate("a man jumps 1000 times")
    assert out.notes == ('repetitions capped at 10 (1000 asked): "jumps"',)
    assert out.plan["notes"] == list(out.notes)
    assert out.human.duration <= MAX_DURATION
    for duration in (60.5, 600.0):
        with pytest.raises(InputError, match="between 0 and 60 s"):
            ComposerGenerator().generate("a person walks", duration=duration)
    assert ComposerGenerator().generate("a person walks", duration=60.0).human.duration == pytest.approx(60.0)


def test_descriptions_within_the_limits_have_no_notes():
    for text in ("a person walks 30 meters", "a person turns 1440 degrees", "someone claps 10 times", "a man waves"):
        assert plan_motion(text).notes == (), text


def test_plan_json_says_what_was_capped(tmp_path):
    from harmon.pipeline import EditOptions, generate
    from harmon.robots import load_robot

    text = "walk forward -5 meters then turn 99999 degrees"
    generate(text, tmp_path / "out", robot=load_robot("gr1t1"), render=False, edit=EditOptions(mode="none"))
    written = json.loads((tmp_path / "out" / "plan.json").read_text())
    assert written["notes"] == ['turn capped at 1440 degrees (99999 asked): "turn"']
    assert written["plan"]["notes"] == written["notes"]
    assert written["plan"]["duration"] < 25.0
