"""Chat completions through the official ``openai`` package, against any compatible endpoint.

OpenAI itself, Gemini's and Azure's OpenAI-compatible endpoints, vLLM, Ollama or a llama.cpp
server: ``--llm MODEL --llm-base-url URL``. The key comes from ``HARMON_LLM_API_KEY``, else
``OPENAI_API_KEY``; it is handed to the client and nowhere else (never logged, never recorded).
A local server without a key gets a placeholder. Images travel as PNG data URLs.

Retries: a 429, a 5xx, a timeout or a connection error is tried again after a back-off that
doubles each time (or the server's ``Retry-After``, when it gives one and it is shorter than a
minute); any other HTTP error fails at once with the status and the server's message.
"""

from __future__ import annotations

import base64
import logging
import os
import time
from typing import Any

from harmon.agents.backend import AgentRequest, Image, LlmOptions, Message
from harmon.agents.errors import LlmRequestError
from harmon.errors import MissingDependencyError

log = logging.getLogger(__name__)

KEY_VARIABLES: tuple[str, ...] = ("HARMON_LLM_API_KEY", "OPENAI_API_KEY")
NO_KEY = "no-key"  # sent to servers that need none (local vLLM, Ollama, llama.cpp)
MAX_RETRY_AFTER = 60.0  # [s] longest server-requested wait honoured


def api_key() -> str | None:
    for name in KEY_VARIABLES:
        value = os.environ.get(name, "").strip()
        if value:
            return value
    return None


def data_url(image: Image) -> str:
    return "data:image/png;base64," + base64.b64encode(image.png).decode("ascii")


def to_openai_messages(messages: tuple[Message, ...]) -> list[dict[str, Any]]:
    """Chat-completions messages; a message with images becomes a list of content parts."""
    out: list[dict[str, Any]] = []
    for m in messages:
        if not m.images:
            out.append({"role": m.role, "content": m.text})
            continue
        parts: list[dict[str, Any]] = []
        for p in m.parts:
            if isinstance(p, Image):
                parts.append({"type": "image_url", "image_url": {"url": data_url(p)}})
            else:
                parts.append({"type": "text", "text": p})
        out.append({"role": m.role, "content": parts})
    return out


class OpenAICompatibleBackend:
    """A model behind an OpenAI-compatible ``/chat/completions`` endpoint."""

    needs_images = True  # a vision-language model looks at the rendered frames

    def __init__(
        self,
        model: str,
        base_url: str | None = None,
        timeout: float = 120.0,  # [s]
        retries: int = 3,
        backoff: float = 1.0,  # [s]
        temperature: float | None = None,
    ) -> None:
        try:
            import openai
        except ImportError:
            raise MissingDependencyError(f"--llm {model}", "the openai package: pip install 'harmon[llm]'") from None
        key = api_key()
        if key is None and base_url is None:
            raise MissingDependencyError(
                f"--llm {model} on api.openai.com",
                "an API key in HARMON_LLM_API_KEY or OPENAI_API_KEY (or --llm-base-url for a local server)",
            )
        self._openai = openai
        self._key = key
        self.model = model
        self.base_url = base_url
        self.retries = max(int(retries), 0)
        self.backoff = float(backoff)
        self.temperature = temperature
        self._client = openai.OpenAI(api_key=key or NO_KEY, base_url=base_url, timeout=float(timeout), max_retries=0)

    @property
    def label(self) -> str:
        return f"{self.model} at {self.base_url or 'api.openai.com'}"

    def _retry_wait(self, attempt: int, exc: Exception) -> float:
        wait = self.backoff * (2.0**attempt)
        response = getattr(exc, "response", None)
        header = response.headers.get("retry-after") if response is not None else None
        try:
            asked = float(header) if header is not None else None
        except ValueError:
            asked = None
        if asked is not None and 0.0 <= asked <= MAX_RETRY_AFTER:
            wait = asked
        return wait

    def _retryable(self, exc: Exception) -> bool:
        oa = self._openai
        if isinstance(exc, (oa.APIConnectionError, oa.RateLimitError, oa.InternalServerError)):
            return True  # APITimeoutError is an APIConnectionError
        return isinstance(exc, oa.APIStatusError) and (exc.status_code >= 500 or exc.status_code in (408, 409))

    def complete(self, request: AgentRequest) -> str:
        oa = self._openai
        kwargs: dict[str, Any] = {"model": self.model, "messages": to_openai_messages(request.messages)}
        if self.temperature is not None:
            kwargs["temperature"] = self.temperature
        for attempt in range(self.retries + 1):
            try:
                response = self._client.chat.completions.create(**kwargs)
            except oa.OpenAIError as exc:
                what = _describe(exc, self._key)
                if not self._retryable(exc):
                    raise LlmRequestError(self.label, f"{request.name}: {what}") from None
                if attempt == self.retries:
                    raise LlmRequestError(
                        self.label, f"{request.name}: {what} (gave up after {attempt + 1} tries)"
                    ) from None
                wait = self._retry_wait(attempt, exc)
                log.warning("%s: %s; trying again in %.1f s", request.name, what, wait)
                time.sleep(wait)
                continue
            choices = getattr(response, "choices", None) or []
            content = choices[0].message.content if choices else None
            return content or ""
        raise AssertionError("unreachable")  # pragma: no cover


def create(options: LlmOptions, model: str) -> OpenAICompatibleBackend:
    """The ``openai`` entry of :data:`harmon.agents.backend.BACKENDS`."""
    return OpenAICompatibleBackend(
        model=model,
        base_url=options.base_url,
        timeout=options.timeout,
        retries=options.retries,
        backoff=options.backoff,
    )


def _describe(exc: Exception, key: str | None) -> str:
    """One line about a failed request, with the key blanked should a server echo it."""
    status = getattr(exc, "status_code", None)
    message = getattr(exc, "message", None) or str(exc) or type(exc).__name__
    message = " ".join(str(message).split())
    if key:
        message = message.replace(key, "***")
    message = message[:200]
    return f"HTTP {status}: {message}" if status is not None else f"{type(exc).__name__}: {message}"
