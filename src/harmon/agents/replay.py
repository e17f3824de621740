"""Answers from a recording: ``--llm replay:DIR/agents`` reruns a past session without a model.

The answers are used as recorded. When a request's text differs from the one recorded (another
description, another motion length), that is kept in :attr:`ReplayBackend.notes`, which the
editing stage reports.
"""

from __future__ import annotations

import json
import threading
from pathlib import Path
from typing import Any

from harmon.agents.backend import AgentRequest, LlmOptions
from harmon.agents.errors import LlmRequestError


class ReplayBackend:
    """Answers request ``name`` (attempt ``k``) with the k-th answer recorded in ``DIR/name.json``."""

    needs_images = False  # the recorded answers do not look at pictures

    def __init__(self, directory: Path) -> None:
        self.directory = Path(directory)
        if not self.directory.is_dir():
            raise LlmRequestError(f"replay:{directory}", "no such folder of recorded exchanges")
        self.label = f"replay:{self.directory}"
        self._lock = threading.Lock()
        self._different: dict[str, tuple[str, str]] = {}  # request -> (recorded text, asked text)

    def _compare(self, request: AgentRequest, record: dict[str, Any]) -> None:
        if request.attempt:
            return
        try:
            recorded = [str(m.get("text", "")) for m in record.get("messages", []) if m.get("role") == "user"]
        except (AttributeError, TypeError):
            recorded = []
        asked = [m.text for m in request.messages if m.role == "user"]
        if recorded[:1] != asked[:1]:
            with self._lock:
                self._different[request.name] = (recorded[0] if recorded else "", asked[0] if asked else "")

    @property
    def notes(self) -> tuple[str, ...]:
        """One line when some recorded exchanges were made for other requests than this run's."""
        with self._lock:
            different = dict(self._different)
        if not different:
            return ()
        names = ", ".join(sorted(different))
        first = different.get("split") or next(iter(different.values()))
        was = " ".join(first[0].split())[:100]
        return (
            f"{self.label} was recorded for other requests ({names}); its answers were used as recorded "
            f"(it was asked: {was!r})",
        )

    def complete(self, request: AgentRequest) -> str:
        path = self.directory / f"{request.name}.json"
        if not path.is_file():
            have = sorted(p.stem for p in self.directory.glob("*.json"))
            raise LlmRequestError(
                self.label, f"no recorded exchange {request.name!r} (have: {', '.join(have) or 'none'})"
            )
        try:
            record = json.loads(path.read_text())
            answer = str(record["attempts"][request.attempt]["answer"])
        except (json.JSONDecodeError, KeyError, IndexError, TypeError, UnicodeDecodeError) as exc:
            raise LlmRequestError(
                self.label, f"{path.name} holds no answer for try {request.attempt + 1} ({exc})"
            ) from None
        self._compare(request, record)
        return answer


def create(options: LlmOptions, directory: str) -> ReplayBackend:
    """The ``replay`` entry of :data:`harmon.agents.backend.BACKENDS`."""
    return ReplayBackend(Path(directory))
