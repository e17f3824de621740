"""Answers from a recording: ``--llm replay:DIR/agents`` reruns a past session without a model."""

from __future__ import annotations

import json
from pathlib import Path

from harmon.agents.backend import AgentRequest
from harmon.agents.errors import LlmRequestError


class ReplayBackend:
    """Answers request ``name`` (attempt ``k``) with the k-th answer recorded in ``DIR/name.json``."""

    def __init__(self, directory: Path) -> None:
        self.directory = Path(directory)
        if not self.directory.is_dir():
            raise LlmRequestError(f"replay:{directory}", "no such folder of recorded exchanges")

    def complete(self, request: AgentRequest) -> str:
        label = f"replay:{self.directory}"
        path = self.directory / f"{request.name}.json"
        if not path.is_file():
            have = sorted(p.stem for p in self.directory.glob("*.json"))
            raise LlmRequestError(label, f"no recorded exchange {request.name!r} (have: {', '.join(have) or 'none'})")
        try:
            attempts = json.loads(path.read_text())["attempts"]
            return str(attempts[request.attempt]["answer"])
        except (json.JSONDecodeError, KeyError, IndexError, TypeError) as exc:
            raise LlmRequestError(label, f"{path.name} holds no answer for try {request.attempt + 1} ({exc})") from None
