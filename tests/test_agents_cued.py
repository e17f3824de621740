"""The generator's cues reach the offline split, head and fingers agents; a model still gets the words."""

from __future__ import annotations

import json

from harmon.agents.backend import AgentRequest, Message
from harmon.agents.cued import CuedBackend
from harmon.cues import HeadCue, MotionCues


class _Seen:
    def __init__(self) -> None:
        self.requests: list[AgentRequest] = []

    def complete(self, request: AgentRequest) -> str:
        self.requests.append(request)
        return "{}"


def test_cues_ride_in_the_context_of_split_head_and_fingers_only():
    cues = MotionCues(duration=3.0, head=(HeadCue(kind="nod", start=0.5, end=2.0, count=2),))
    seen = _Seen()
    backend = CuedBackend(seen, cues)
    for role in ("split", "head", "fingers", "classify", "judge", "adjust"):
        message = Message("user", (f"Human motion: a person nods ({role})",))
        backend.complete(AgentRequest(role=role, name=role, messages=(message,), context={"text": "a person nods"}))
    got = {r.role: r for r in seen.requests}
    assert all(got[r].context["cues"] is cues for r in ("split", "head", "fingers"))
    assert all("cues" not in got[r].context for r in ("classify", "judge", "adjust"))
    assert got["split"].messages[0].text == "Human motion: a person nods (split)"  # what a model reads


def test_the_pipeline_turns_the_head_when_the_plan_says(tmp_path):
    """ "walks forward and then looks to the left": the robot's head turns once the walk is over (the
    plan's time), not at a fraction of the motion guessed from the words."""
    from harmon.pipeline import generate
    from harmon.robots import load_robot

    text = "a person walks forward and then looks to the left"
    result = generate(text, tmp_path / "out", robot=load_robot("gr1t1"), render=False)
    plan = json.loads((tmp_path / "out" / "plan.json").read_text())["plan"]
    (walk,), (look,) = plan["actions"], plan["head"]
    assert (
        result.report["edit"]["split"]["head_motion"]
        == f"a person looks left from {look['start']:.1f} s to {look['end']:.1f} s"
    )
    keys = result.report["edit"]["head"]["keyframes"]
    turned = [k["keyframe"] / result.motion.fps for k in keys if k["head_yaw"] > 40.0]
    assert turned and walk["end"] - 0.1 <= min(turned) <= look["start"] + 0.6
