"""Asking one role: send, find the JSON, validate it, re-ask once, record the exchange.

Each exchange is written to ``DIR/agents/<name>.json``: the messages (text, and the labels of the
images, never their pixels), every raw answer, what was wrong with an unusable one, and the
validated result. ``--llm replay:DIR/agents`` answers from these files.
"""

from __future__ import annotations

import json
import logging
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from harmon.agents.backend import AgentRequest, Message, ModelBackend
from harmon.agents.errors import AgentAnswerError
from harmon.agents.jsontext import NoJsonError, extract_json

log = logging.getLogger(__name__)

M = TypeVar("M", bound=BaseModel)
RECORD_VERSION = 1


def message_record(message: Message) -> dict[str, Any]:
    return {
        "role": message.role,
        "text": message.text,
        "images": [image.label for image in message.images],
    }


@dataclass
class Recorder:
    """Writes one JSON file per exchange into ``directory`` (nothing when it is None)."""

    directory: Path | None
    backend: str = ""  # e.g. "offline", "gpt-4o at https://..."; never a key
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    _count: int = 0

    def write(self, name: str, record: dict[str, Any]) -> None:
        if self.directory is None:
            return
        with self._lock:
            self._count += 1
            order = self._count
            self.directory.mkdir(exist_ok=True)  # its parent, the run's folder, exists (or the run was stopped)
        body = {"version": RECORD_VERSION, "order": order, "backend": self.backend, **record}
        path = self.directory / f"{name}.json"
        tmp = path.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(body, indent=2, ensure_ascii=False) + "\n")
        tmp.replace(path)


@dataclass
class HeldRecorder(Recorder):
    """A recorder for exchanges made before their run's folder exists: it keeps them until ``save``."""

    held: list[tuple[str, dict[str, Any]]] = field(default_factory=list)

    def write(self, name: str, record: dict[str, Any]) -> None:
        if self.directory is None:
            self.held.append((name, record))
            return
        super().write(name, record)

    def save(self, directory: Path) -> None:
        """Write what was held into ``directory`` (the run's ``agents/``) and go on writing there."""
        self.directory = directory
        held, self.held = self.held, []
        for name, record in held:
            super().write(name, record)


def _problem(exc: Exception) -> str:
    if isinstance(exc, ValidationError):
        parts = []
        for err in exc.errors()[:5]:
            where = ".".join(str(x) for x in err.get("loc", ())) or "answer"
            parts.append(f"{where}: {err.get('msg', '')}")
        return "; ".join(parts)
    return str(exc)


def _correction(problem: str) -> str:
    return (
        f"That reply could not be used: {problem}. Answer again with only the JSON value, "
        "following the template exactly (every key present, numbers as plain numbers)."
    )


def ask(
    backend: ModelBackend,
    request: AgentRequest,
    schema: type[M],
    recorder: Recorder | None = None,
    context: dict[str, Any] | None = None,
) -> M:
    """The validated answer of ``request``; one re-ask on an unusable reply, then AgentAnswerError."""
    attempts: list[dict[str, Any]] = []
    started = time.perf_counter()
    current = request
    result: M | None = None
    problem = ""
    answer = ""
    for _ in range(2):
        sent_at = time.perf_counter()
        try:
            answer = backend.complete(current)
        except Exception as exc:
            if recorder is not None:
                recorder.write(
                    request.name,
                    {
                        "role": request.role,
                        "name": request.name,
                        "messages": [message_record(m) for m in request.messages],
                        "attempts": attempts,
                        "error": str(exc),
                        "result": None,
                    },
                )
            raise
        entry: dict[str, Any] = {"answer": answer, "seconds": round(time.perf_counter() - sent_at, 3)}
        try:
            result = schema.model_validate(extract_json(answer), context=context or {})
        except (NoJsonError, ValidationError, ValueError, TypeError) as exc:
            problem = _problem(exc)
            entry["problem"] = problem
            attempts.append(entry)
            log.warning("%s: unusable answer (%s)", request.name, problem)
            current = current.followed_by(answer, _correction(problem))
            continue
        attempts.append(entry)
        break
    if recorder is not None:
        recorder.write(
            request.name,
            {
                "role": request.role,
                "name": request.name,
                "seconds": round(time.perf_counter() - started, 3),
                "messages": [message_record(m) for m in request.messages],
                "attempts": attempts,
                "result": None if result is None else result.model_dump(mode="json"),
            },
        )
    if result is None:
        raise AgentAnswerError(request.role, f"no usable answer after a re-ask: {problem}", answer)
    return result
