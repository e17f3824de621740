"""A spec being inferred: values by dotted field, and why each guessed or undecided one is so."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass
class Draft:
    """The spec's values (TOML tables as nested dicts) with the notes ``harmon robot init`` writes."""

    values: dict[str, Any] = field(default_factory=dict)
    guesses: dict[str, str] = field(default_factory=dict)  # dotted field -> what the guess rests on
    undecided: dict[str, str] = field(default_factory=dict)  # dotted field -> why it was left empty
    notes: list[str] = field(default_factory=list)  # what the reader should know besides
    warnings: list[str] = field(default_factory=list)  # what will show in motions unless fixed, one line each

    def set(self, dotted: str, value: Any, guess: str | None = None) -> None:
        """Set ``dotted`` (``"keypoints.head"``); ``guess`` says what the value rests on."""
        *tables, key = dotted.split(".")
        node = self.values
        for table in tables:
            node = node.setdefault(table, {})
        node[key] = value
        if guess:
            self.guesses[dotted] = guess

    def leave_empty(self, dotted: str, value: Any, why: str) -> None:
        """Write ``dotted`` empty (``""`` or ``[]``) and say why it could not be decided."""
        self.set(dotted, value)
        self.undecided[dotted] = why

    def get(self, dotted: str, default: Any = None) -> Any:
        node: Any = self.values
        for key in dotted.split("."):
            if not isinstance(node, dict) or key not in node:
                return default
            node = node[key]
        return node
