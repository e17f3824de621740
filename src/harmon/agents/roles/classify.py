"""classify: can wrist-primitive editing help this description at all?"""

from __future__ import annotations

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import AgentRequest, Message, ModelBackend
from harmon.agents.prompts import prompt
from harmon.agents.schemas import ClassifyAnswer


def classify(backend: ModelBackend, text: str, recorder: Recorder | None = None) -> ClassifyAnswer:
    """The verdict on the whole description ``text`` (it needs no split, so it is asked beside it)."""
    request = AgentRequest(
        role="classify",
        name="classify",
        messages=(Message("system", (prompt("classify"),)), Message("user", (f"Human motion: {text}",))),
        context={"text": text},
    )
    return ask(backend, request, ClassifyAnswer, recorder)
