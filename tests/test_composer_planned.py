"""``--llm`` with the composer: a model reads the description into a plan in the composer's own
vocabulary, validated before use, against the scripted chat server (a real HTTP server on 127.0.0.1)."""

from __future__ import annotations

import json

import pytest

from harmon.evaluate.signals import Signals
from harmon.motion.generators.composer.kinds import KINDS
from harmon.motion.generators.composer.planned import ModelPlan
from harmon.motion.generators.composer.vocabulary import plan_schema, vocabulary, vocabulary_table
from harmon.pipeline import EditOptions, generate
from harmon.robots import load_robot
from tests.chat_server import ChatServer, Reply

TEXT = "a person walks forward two meters while waving with the left hand, then walks in a figure eight and juggles"
PLAN = {
    "steps": [
        {"phrase": "walks forward two meters", "kind": "walk", "direction": "forward", "distance": 2.0},
        {"phrase": "waving with the left hand", "kind": "wave", "side": "left", "with_previous": True},
        {"phrase": "walks in a figure eight", "kind": "walk", "direction": "figure_eight"},
    ],
    "not_done": [{"phrase": "juggles", "why": "no kind juggles"}],
}


def _generate(tmp_path, answers: list[str], text: str = TEXT, robot: str = "gr1t1"):
    """``generate`` with the model at a scripted server answering the plan role with ``answers`` in turn."""

    def script(role: str, body: dict, n: int) -> Reply:
        assert role == "plan"
        return Reply(answers[min(n, len(answers) - 1)])

    with ChatServer(script) as server:
        edit = EditOptions(mode="none", llm="test-model", base_url=server.base_url)
        result = generate(text, tmp_path / "out", robot=load_robot(robot), render=False, edit=edit)
    return result, server


def test_the_models_plan_is_what_the_robot_does(tmp_path):
    result, server = _generate(tmp_path, [json.dumps(PLAN)])
    assert server.roles() == ["plan"]
    s = Signals(result.motion, robot=load_robot("gr1t1"))
    plan = json.loads((tmp_path / "out" / "plan.json").read_text())["plan"]
    walked = int(round(plan["actions"][0]["end"] * result.motion.fps))  # the straight walk's end
    assert s["root.x"][walked] == pytest.approx(2.0, abs=0.15)  # metres on the robot
    up = s["pos.left_hand.z"] > s["pos.left_shoulder.z"]
    assert up[:walked].mean() > 0.3  # waving while walking
    assert s["root.yaw"].max() > 300.0 and abs(s["root.yaw"][-1]) < 20.0  # both loops of the eight
    assert plan["extra"]["planned_by"].startswith("test-model")
    reading = {r["words"]: r for r in plan["reading"]}
    assert reading["waving with the left hand"]["items"] == ["actions/1"]
    assert 'not done: "juggles" (no kind juggles)' in result.notes
    assert reading["juggles"]["items"] == []
    exchange = json.loads((tmp_path / "out" / "agents" / "plan.json").read_text())
    assert exchange["role"] == "plan" and exchange["result"]["steps"][0]["kind"] == "walk"


def test_the_prompt_carries_the_vocabulary_and_the_schema(tmp_path):
    _, server = _generate(tmp_path, [json.dumps(PLAN)])
    system = server.requests[0]["body"]["messages"][0]["content"]
    assert "- wave (arms;" in system and "figure_eight" in system and '"with_previous"' in system
    assert server.requests[0]["body"]["messages"][1]["content"] == f"Human motion: {TEXT}"


def test_an_answer_outside_the_vocabulary_is_asked_again_with_the_reason(tmp_path):
    wrong = {"steps": [{"phrase": "juggles", "kind": "juggling_act"}], "not_done": []}
    _, server = _generate(tmp_path, [json.dumps(wrong), json.dumps(PLAN)])
    assert server.roles() == ["plan", "plan"]
    correction = server.requests[1]["body"]["messages"][-1]["content"]
    assert "unknown kind 'juggling_act'" in correction
    assert json.loads((tmp_path / "out" / "plan.json").read_text())["plan"]["extra"]["planned_by"]


def test_an_unusable_plan_falls_back_to_the_composers_own_reading_and_says_so(tmp_path):
    wrong = {"steps": [{"phrase": "walks", "kind": "walk", "direction": "sideways_up"}], "not_done": []}
    result, server = _generate(tmp_path, [json.dumps(wrong)], text="a person walks forward two meters")
    assert server.roles() == ["plan", "plan"]
    assert any(n.startswith("the model's plan could not be used") and "sideways_up" in n for n in result.notes)
    s = Signals(result.motion, robot=load_robot("gr1t1"))
    assert s["root.x"][-1] == pytest.approx(2.0, abs=0.1)  # read offline: still two metres


def test_a_field_the_kind_does_not_read_is_named_not_dropped(tmp_path):
    plan = {"steps": [{"phrase": "waves for three meters", "kind": "wave", "distance": 3.0}], "not_done": []}
    result, _ = _generate(tmp_path, [json.dumps(plan)], text="a person waves for three meters")
    assert 'not done: distance for wave ("waves for three meters")' in result.notes


def test_the_vocabulary_and_schema_come_from_every_kind_record():
    names = set(vocabulary())
    assert names == {n for n, k in KINDS.items() if k.behaviour is not None or k.family == "hand"}
    schema = plan_schema()
    step = schema["properties"]["steps"]["items"]
    assert set(step["properties"]["kind"]["enum"]) == names
    assert {"zigzag", "figure_eight", "spiral", "circle"} <= set(step["properties"]["direction"]["enum"])
    assert len(vocabulary_table().splitlines()) == len(names)
    ModelPlan.model_validate(PLAN)  # the example in the prompt's spirit validates
