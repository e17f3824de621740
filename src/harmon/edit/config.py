"""The editing stage's options: the mode, the agents' model and the wrist primitives."""

from __future__ import annotations

from dataclasses import dataclass

from harmon.choices import EditMode, Primitives
from harmon.configs import When, check_fields, option

ARM_MODES = ("harmon", "vlm-only", "no-head-finger")  # the modes whose judge/adjust loop moves the arms


def _is_model(llm: str) -> bool:
    from harmon.agents.backend import backend_kind

    return backend_kind(llm)[0] == "openai"


@dataclass(frozen=True)
class EditConfig:
    """How the editing stage runs (``mode`` "none" skips it)."""

    mode: EditMode = option(
        "harmon", help="Editing: harmon (head, fingers, arm adjustment), or a baseline of the paper; none skips it."
    )
    llm: str = option(
        "offline",
        help="Editing agents: offline (rules, no model), replay:DIR/agents, or a model name at an OpenAI-compatible "
        "endpoint, also written openai:MODEL (key from HARMON_LLM_API_KEY or OPENAI_API_KEY).",
        metavar="offline|replay:DIR|MODEL",
        when=When("mode", test=lambda mode: mode != "none", text="when editing (not with --mode none)"),
    )
    base_url: str | None = option(
        None,
        help="Base URL of the OpenAI-compatible endpoint (OpenAI, Gemini, Azure, vLLM, Ollama, llama.cpp), with a model.",
        flag="--llm-base-url",
        metavar="URL",
        when=When("llm", test=_is_model, text="with a model (--llm MODEL)"),
    )
    primitives: Primitives = option(
        "fixed",
        help="Wrist primitives: fixed (the paper's distances) or flexible (each command its distance).",
        when=When("mode", ARM_MODES, text="when the arms are adjusted"),
    )

    def __post_init__(self) -> None:
        check_fields(self)

    def check(self) -> None:
        """Refuse a model option that cannot work before any stage runs (the backend is made once)."""
        if self.mode != "none":
            from harmon.agents.backend import LlmOptions, make_backend

            make_backend(LlmOptions(llm=self.llm, base_url=self.base_url))


__all__ = ["ARM_MODES", "EditConfig"]
