"""Errors of the agents: a model that cannot be reached, or whose answer cannot be used."""

from __future__ import annotations

from harmon.errors import HarmonError


class LlmRequestError(HarmonError):
    """The model backend could not produce an answer (unreachable, refused, out of retries)."""

    def __init__(self, backend: str, problem: str) -> None:
        self.backend = backend
        self.problem = problem
        super().__init__(f"LLM backend {backend}: {problem}")


class AgentAnswerError(HarmonError):
    """A role's answer was still unusable after the re-ask."""

    def __init__(self, role: str, problem: str, answer: str = "") -> None:
        self.role = role
        self.problem = problem
        self.answer = answer
        shown = " ".join(answer.split())[:160]
        tail = f" (answer began: {shown!r})" if shown else ""
        super().__init__(f"{role} agent: {problem}{tail}")
