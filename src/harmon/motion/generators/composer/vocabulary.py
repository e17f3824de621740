"""The composer's vocabulary as a language model is shown it: each kind's fields, directions and
styles read from its record (``kinds/``), and the JSON schema of a plan written in that vocabulary.

A model that reads a description (``--llm``) answers with steps in these words; ``planned.py``
validates them against the same tables and resolves them as the parser's phrases are resolved.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from harmon.cues import GESTURES
from harmon.motion.generators.composer.kinds import KINDS, Kind
from harmon.motion.generators.composer.kinds.record import VALUE_FIELDS
from harmon.motion.generators.composer.resolve_cues import LOOKS
from harmon.motion.generators.composer.words import PLACES, TARGET_ALIASES

SIDES = ("left", "right", "both")
PATHS = (
    "forward backward left right forward_left forward_right circle curve zigzag figure_eight spiral "
    "back_and_forth left_and_right clockwise counterclockwise outward"
).split()  # the ways a walk, jog or run goes
GAIT_FIELDS = ("distance", "steps", "angle", "size", "count", "speed", "scale", "style", "target")
OWN: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {  # kind -> (fields, directions) its resolver reads
    "turn": (("angle", "speed", "style"), ("left", "right", "around")),
    "jump": (
        ("count", "distance", "angle", "speed", "scale", "style", "side"),
        ("forward", "backward", "left", "right", "around"),
    ),
    "pushed": (("scale", "distance"), ("forward", "backward", "left", "right")),
    "stumble": (("scale", "distance"), ("forward", "backward", "left", "right")),
    "kick": (("count", "speed", "scale"), ("forward", "side", "backward", "left", "right", "up")),
    "lift_leg": (("hold", "scale", "speed"), ("forward", "backward", "side")),
    "head:look": (("count",), LOOKS),
    "head:tilt": (("count",), ("left", "right")),
}
STYLES = {"walk": ("sneak", "march", "climb"), "turn": ("spin",), "jump": ("hop", "jack")}
TARGETS = tuple(sorted(set(TARGET_ALIASES.values()) | set(PLACES.values())))


@dataclass(frozen=True)
class KindWords:
    """What a plan step of one kind may say."""

    name: str
    family: str
    fields: tuple[str, ...]  # besides kind, phrase and with_previous
    directions: tuple[str, ...]
    styles: tuple[str, ...]
    says: str  # a few words that name it in a description

    def line(self) -> str:
        """One line of the vocabulary table shown to the model."""
        parts = [f"{self.name} ({self.family}; e.g. {self.says})"]
        if self.fields:
            parts.append("fields: " + ", ".join(self.fields))
        if self.directions:
            parts.append("direction: " + " | ".join(self.directions))
        if self.styles:
            parts.append("style: " + " | ".join(self.styles))
        return "- " + "; ".join(parts)


def _words_of(kind: Kind) -> KindWords:
    fields: list[str] = []
    directions: tuple[str, ...] = kind.directions
    if kind.path == "gait":
        fields, directions = list(GAIT_FIELDS), tuple(PATHS)
    elif kind.name in OWN:
        fields, directions = list(OWN[kind.name][0]), OWN[kind.name][1]
    else:
        fields = sorted(kind.takes & VALUE_FIELDS)
        if kind.family == "head" or kind.cue in ("count", "fingers"):
            fields = ["count"] if kind.cue not in ("look", "tilt") else fields
    if kind.sided and "side" not in fields:
        fields.insert(0, "side")
    if directions and "direction" not in fields:
        fields.append("direction")
    styles = STYLES.get(kind.name, kind.styles or tuple(sorted(set(kind.style_words.values()))))
    if styles and "style" not in fields:
        fields.append("style")
    says = ", ".join(dict.fromkeys(p.words.split()[0].split("|")[0] for p in kind.phrases[:3])) or kind.cue
    return KindWords(kind.name, kind.family, tuple(fields), tuple(directions), tuple(styles), says)


@lru_cache(maxsize=1)
def vocabulary() -> dict[str, KindWords]:
    """Every kind a plan may name (body actions, "head:<cue>", "hand:<gesture>"), by name."""
    return {
        name: _words_of(kind) for name, kind in KINDS.items() if kind.behaviour is not None or kind.family == "hand"
    }


def vocabulary_table() -> str:
    """The kinds, one line each, for the model's prompt."""
    return "\n".join(words.line() for words in vocabulary().values())


@lru_cache(maxsize=1)
def plan_schema() -> dict[str, Any]:
    """JSON schema of a plan: ``steps`` in the vocabulary's words, and the phrases ``not_done``."""
    words = vocabulary()
    number = {"type": "number"}
    step = {
        "type": "object",
        "properties": {
            "phrase": {"type": "string", "description": "the words of the description this step does"},
            "kind": {"enum": sorted(words)},
            "with_previous": {"type": "boolean", "description": "at the same time as the step before"},
            "side": {"enum": list(SIDES)},
            "direction": {"enum": sorted({d for w in words.values() for d in w.directions})},
            "count": {"type": "number", "minimum": 1, "description": "repetitions (1.5 for one and a half circles)"},
            "steps": {"type": "integer", "minimum": 1},
            "distance": {**number, "exclusiveMinimum": 0, "description": "[m] travelled"},
            "size": {**number, "exclusiveMinimum": 0, "description": "[m] across the path"},
            "angle": {**number, "description": "[deg] turned, + to the left"},
            "speed": {**number, "minimum": 0.4, "maximum": 2.5, "description": "tempo factor, 1 normal"},
            "scale": {**number, "minimum": 0.4, "maximum": 2.0, "description": "size factor, 1 normal"},
            "hold": {**number, "exclusiveMinimum": 0, "description": "[s] held"},
            "target": {"enum": list(TARGETS)},
            "style": {"enum": sorted({s for w in words.values() for s in w.styles})},
        },
        "required": ["phrase", "kind"],
        "additionalProperties": False,
    }
    not_done = {
        "type": "object",
        "properties": {"phrase": {"type": "string"}, "why": {"type": "string"}},
        "required": ["phrase", "why"],
        "additionalProperties": False,
    }
    return {
        "type": "object",
        "properties": {"steps": {"type": "array", "items": step}, "not_done": {"type": "array", "items": not_done}},
        "required": ["steps", "not_done"],
        "additionalProperties": False,
        "description": f"hand gestures: {', '.join(GESTURES)}",
    }
