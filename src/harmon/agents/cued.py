"""A backend that hands a generator's head and hand cues to the split, head and fingers roles.

The cues travel in each request's ``context`` (typed facts, never sent to a model): the offline
agents answer from them; a language model still reads the description, as in the paper.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from harmon.agents.backend import AgentRequest, ModelBackend
from harmon.cues import MotionCues

CUED_ROLES = frozenset({"split", "head", "fingers"})


@dataclass(frozen=True)
class CuedBackend:
    """``inner`` with ``cues`` added to the context of the split, head and fingers requests."""

    inner: ModelBackend
    cues: MotionCues

    @property
    def label(self) -> str:
        return self.inner.label

    @property
    def needs_images(self) -> bool:
        return self.inner.needs_images

    @property
    def notes(self) -> tuple[str, ...]:
        """The inner backend's notes (a replay recorded for other requests)."""
        return tuple(getattr(self.inner, "notes", ()))

    def complete(self, request: AgentRequest) -> str:
        if request.role in CUED_ROLES:
            request = replace(request, context={**request.context, "cues": self.cues})
        return self.inner.complete(request)
