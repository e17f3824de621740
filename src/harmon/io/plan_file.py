"""``plan.json``: the timed entries of a motion plan, as the render and the viewer read them.

The composer writes ``{"text", "generator", "plan": {"actions": [...], "head": [...], "hands": [...]}}``
(schema ``harmon.motion_plan/1``); each entry has a ``kind``, ``start`` and ``end`` [s] and may have
a ``side`` or ``direction``. Entries without usable times are skipped; other generators' plans
(or none) give no entries.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harmon.errors import InputError

FILE_NAME = "plan.json"
LANES = (("actions", "body"), ("head", "head"), ("hands", "hands"))


@dataclass(frozen=True)
class PlanEntry:
    """One timed entry of a motion plan."""

    kind: str  # e.g. "wave", "nod"
    lane: str  # body | head | hands
    start: float  # [s]
    end: float  # [s], >= start
    side: str | None  # left | right | both | None
    direction: str | None

    @property
    def label(self) -> str:
        detail = self.side or self.direction
        return f"{self.kind} ({detail})" if detail else self.kind


def plan_entries(plan: Any) -> tuple[PlanEntry, ...]:
    """Every timed entry of a parsed ``plan.json`` (or of the bare plan), in start order."""
    if not isinstance(plan, dict):
        return ()
    body = plan.get("plan", plan)
    if not isinstance(body, dict):
        return ()
    out = []
    for key, lane in LANES:
        entries = body.get(key)
        for entry in entries if isinstance(entries, list) else []:
            if not isinstance(entry, dict):
                continue
            try:
                start, end = float(entry["start"]), float(entry["end"])
            except (KeyError, TypeError, ValueError):
                continue
            side, direction = entry.get("side"), entry.get("direction")
            out.append(
                PlanEntry(
                    kind=str(entry.get("kind", key)),
                    lane=lane,
                    start=start,
                    end=max(start, end),
                    side=side if isinstance(side, str) and side else None,
                    direction=direction if isinstance(direction, str) and direction else None,
                )
            )
    return tuple(sorted(out, key=lambda e: (e.start, e.lane)))


def read_plan(path: Path | str) -> dict | None:
    """The parsed plan file, or None when there is none; an unreadable one is an :class:`InputError`."""
    path = Path(path)
    if not path.is_file():
        return None
    try:
        plan = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise InputError(str(path), f"cannot read the motion plan ({exc})") from None
    return plan if isinstance(plan, dict) else None
