"""Offline agents: the six roles answered by deterministic rules, so editing runs without a model.

They read the typed facts in a request's ``context`` (the words, the motion length, the
keypoints at the sampled frames, the generator's head and hand cues when it gave them) instead of
its pictures, and answer with the same JSON a model would give, which then goes through the same
validation.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

from harmon.agents.backend import AgentRequest, LlmOptions
from harmon.agents.errors import LlmRequestError
from harmon.agents.offline.classify import classify_answer
from harmon.agents.offline.fingers import fingers_answer
from harmon.agents.offline.head import head_answer
from harmon.agents.offline.judge import adjust_answer, judge_answer
from harmon.agents.offline.split import body_part, split_answer

_RULES: dict[str, Callable[[dict[str, Any]], Any]] = {
    "split": lambda c: split_answer(c["text"], c.get("cues")),
    "head": lambda c: head_answer(c["text"], c["num_frames"], c["fps"], c.get("cues")),
    "fingers": lambda c: fingers_answer(c["text"], c["num_frames"], c["num_sampled"], c.get("cues")),
    "classify": lambda c: classify_answer(body_part(c["text"])),  # classify reads the whole description
    "judge": lambda c: judge_answer(c["text"], c["observation"]),
    "adjust": lambda c: adjust_answer(c["text"], c["observation"], c.get("primitives", "fixed")),
}


class OfflineBackend:
    """Rule-based answers for every role."""

    label = "offline"
    needs_images = False  # the rules read the keypoints in the request's context

    def complete(self, request: AgentRequest) -> str:
        rule = _RULES.get(request.role)
        if rule is None:
            raise LlmRequestError("offline", f"no rules for role {request.role!r}")
        try:
            answer = rule(dict(request.context))
        except KeyError as exc:
            raise LlmRequestError("offline", f"{request.name}: the request lacks {exc}") from None
        return "```json\n" + json.dumps(answer, indent=2) + "\n```"


def create(options: LlmOptions, value: str) -> OfflineBackend:
    """The ``offline`` entry of :data:`harmon.agents.backend.BACKENDS`."""
    return OfflineBackend()
