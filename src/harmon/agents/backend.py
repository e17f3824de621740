"""What a model backend is asked, and the backends Harmon knows by name.

A backend answers one ``AgentRequest`` with the raw text of a reply. The request carries the
chat messages a language model would read (text and PNG images) and, in ``context``, the same
facts as typed values for the offline rule-based agents (which cannot look at pictures).

``--llm`` values: ``offline`` (default), ``replay:DIR`` (answers recorded under ``DIR``), and
anything else names a model behind an OpenAI-compatible chat-completions endpoint
(``openai:NAME`` says so explicitly).
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol, cast

from harmon.choices import LlmKind
from harmon.errors import InputError, UnknownNameError
from harmon.registry import Registry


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

    @property
    def label(self) -> str:
        """How the backend is named in recordings and reports (never a key)."""
        ...

    @property
    def needs_images(self) -> bool:
        """Whether its requests should carry rendered frames."""
        ...

    def complete(self, request: AgentRequest) -> str: ...


@dataclass(frozen=True)
class LlmOptions:
    """How to reach a model; the API key is read from the environment, never stored here."""

    llm: str = "offline"  # offline | replay:DIR | MODEL | openai:MODEL
    base_url: str | None = None
    timeout: float = 120.0  # [s] per HTTP request
    retries: int = 3  # extra tries after a 429, 5xx, timeout or connection error
    backoff: float = 1.0  # [s] first wait between tries, doubled each time


# kind -> "module:factory"; a factory takes (LlmOptions, the value after "kind:") and returns a ModelBackend
BACKENDS: Registry[Callable[[LlmOptions, str], ModelBackend]] = Registry(
    "LLM backend",
    {
        "offline": "harmon.agents.offline:create",
        "replay": "harmon.agents.replay:create",
        "openai": "harmon.agents.client:create",
    },
)
KEYWORDS: tuple[str, ...] = ("offline", "replay")  # --llm words that are not model names
CHOICES: tuple[str, ...] = ("offline", "replay:DIR", "MODEL", "openai:MODEL")


def backend_kind(llm: str) -> tuple[LlmKind, str]:
    """(backend kind, its argument) for an ``--llm`` value; a near-miss of a keyword is refused.

    ``ofline`` or ``Replay`` is a typo, not a model name: it fails with ``InputError`` (a model
    really named like that is ``openai:NAME``).
    """
    text = (llm or "offline").strip()
    kind, sep, value = text.partition(":")
    if sep and kind in BACKENDS:
        if not value.strip():
            raise UnknownNameError("LLM", text, CHOICES)
        return cast(LlmKind, kind), value.strip()
    if text == "offline":
        return "offline", ""
    near = difflib.get_close_matches(text.lower(), KEYWORDS, n=1, cutoff=0.7)
    if near:
        hint = "replay:DIR/agents" if near[0] == "replay" else near[0]
        raise InputError("--llm", f"{text!r} is not {hint!r}; for a model really named {text!r} write openai:{text}")
    return "openai", text


def make_backend(options: LlmOptions) -> ModelBackend:
    kind, value = backend_kind(options.llm)
    return BACKENDS.create(kind, options, value)
