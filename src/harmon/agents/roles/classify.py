"""classify: can wrist-primitive editing help this description at all?"""

from __future__ import annotations

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import AgentRequest, Message, ModelBackend
from harmon.agents.prompts import prompt
from harmon.agents.schemas import ClassifyAnswer


def classify(backend: ModelBackend, body_text: str, recorder: Recorder | None = None) -> ClassifyAnswer:
    request = AgentRequest(
        role="classify",
        name="classify",
        messages=(Message("system", (prompt("classify"),)), Message("user", (f"Human motion: {body_text}",))),
        context={"text": body_text},
    )
    return ask(backend, request, ClassifyAnswer, recorder)
