"""split: the description becomes head, hand and body descriptions."""

from __future__ import annotations

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import AgentRequest, Message, ModelBackend
from harmon.agents.prompts import prompt
from harmon.agents.schemas import SplitAnswer


def split(backend: ModelBackend, text: str, recorder: Recorder | None = None) -> SplitAnswer:
    request = AgentRequest(
        role="split",
        name="split",
        messages=(
            Message("system", (prompt("split"),)),
            Message("user", (f"Human motion: {text}",)),
        ),
        context={"text": text},
    )
    return ask(backend, request, SplitAnswer, recorder)
