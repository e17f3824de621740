"""plan: the description becomes a plan in the motion composer's vocabulary (``--llm`` with the composer).

The vocabulary and the answer's model come from the caller (the composer), so this role knows
nothing of motion kinds: it sends the description with the vocabulary table and the JSON schema,
and returns the answer validated by ``schema``.
"""

from __future__ import annotations

import json
from typing import Any, TypeVar

from pydantic import BaseModel

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import AgentRequest, Message, ModelBackend
from harmon.agents.prompts import prompt

M = TypeVar("M", bound=BaseModel)


def plan(
    backend: ModelBackend,
    text: str,
    schema: type[M],
    vocabulary: str,
    json_schema: dict[str, Any],
    recorder: Recorder | None = None,
) -> M:
    """The validated plan of description ``text``; one re-ask on an unusable answer, then AgentAnswerError."""
    system = prompt("plan", vocabulary=vocabulary, schema=json.dumps(json_schema, indent=1))
    request = AgentRequest(
        role="plan",
        name="plan",
        messages=(Message("system", (system,)), Message("user", (f"Human motion: {text}",))),
        context={"text": text},
    )
    return ask(backend, request, schema, recorder)
