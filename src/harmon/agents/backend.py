"""What a model backend is asked, and the backends Harmon knows by name.

A backend answers one ``AgentRequest`` with the raw text of a reply. The request carries the
chat messages a language model would read (text and PNG images) and, in ``context``, the same
facts as typed values for the offline rule-based agents (which cannot look at pictures).

``--llm`` values: ``offline`` (default), ``replay:DIR`` (answers recorded under ``DIR``), and
anything else names a model behind an OpenAI-compatible chat-completions endpoint
(``openai:NAME`` says so explicitly).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, Protocol

from harmon.errors import UnknownNameError


@dataclass(frozen=True)
class Image:
    """A PNG picture shown to the model; only ``label`` is ever written to a recording."""

    png: bytes
    label: str  # e.g. "frames/frame_01.png"


@dataclass(frozen=True)
class Message:
    role: Literal["system", "user", "assistant"]
    parts: tuple[str | Image, ...]  # text and images, in reading order

    @property
    def text(self) -> str:
        return "\n".join(p for p in self.parts if isinstance(p, str))

    @property
    def images(self) -> tuple[Image, ...]:
        return tuple(p for p in self.parts if isinstance(p, Image))


@dataclass(frozen=True)
class AgentRequest:
    role: str  # split | head | fingers | classify | judge | adjust
    name: str  # unique within a run, e.g. "judge_round1"; names the recording
    messages: tuple[Message, ...]
    context: Mapping[str, Any] = field(default_factory=dict)  # typed facts for offline agents
    attempt: int = 0  # 0 first ask, 1 the re-ask after an unusable answer

    def followed_by(self, answer: str, correction: str) -> AgentRequest:
        """The re-ask: this conversation, the unusable answer, and what was wrong with it."""
        extra = (Message("assistant", (answer,)), Message("user", (correction,)))
        return AgentRequest(self.role, self.name, self.messages + extra, self.context, self.attempt + 1)


class ModelBackend(Protocol):
    """Anything that answers an agent request with the text of a reply."""

    def complete(self, request: AgentRequest) -> str: ...


@dataclass(frozen=True)
class LlmOptions:
    """How to reach a model; the API key is read from the environment, never stored here."""

    llm: str = "offline"  # offline | replay:DIR | MODEL | openai:MODEL
    base_url: str | None = None
    timeout: float = 120.0  # [s] per HTTP request
    retries: int = 3  # extra tries after a 429, 5xx, timeout or connection error
    backoff: float = 1.0  # [s] first wait between tries, doubled each time


def _offline(options: LlmOptions, value: str) -> ModelBackend:
    from harmon.agents.offline import OfflineBackend

    return OfflineBackend()


def _replay(options: LlmOptions, value: str) -> ModelBackend:
    from harmon.agents.replay import ReplayBackend

    return ReplayBackend(Path(value))


def _openai(options: LlmOptions, value: str) -> ModelBackend:
    from harmon.agents.client import OpenAICompatibleBackend

    return OpenAICompatibleBackend(
        model=value,
        base_url=options.base_url,
        timeout=options.timeout,
        retries=options.retries,
        backoff=options.backoff,
    )


BACKENDS: dict[str, Callable[[LlmOptions, str], ModelBackend]] = {
    "offline": _offline,
    "replay": _replay,
    "openai": _openai,
}


def backend_kind(llm: str) -> tuple[str, str]:
    """(backend name, its argument) for an ``--llm`` value."""
    text = (llm or "offline").strip()
    kind, sep, value = text.partition(":")
    if sep and kind in BACKENDS:
        if not value:
            raise UnknownNameError("LLM", text, ["offline", "replay:DIR", "MODEL", "openai:MODEL"])
        return kind, value
    if text == "offline":
        return "offline", ""
    return "openai", text


def make_backend(options: LlmOptions) -> ModelBackend:
    kind, value = backend_kind(options.llm)
    return BACKENDS[kind](options, value)
