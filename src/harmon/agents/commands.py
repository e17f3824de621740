"""The wrist-primitive command language of the adjust agent (paper appendix, control primitives).

Fixed primitives: ``move_up``, ``move_down``, ``move_left``, ``move_right`` 20 cm,
``move_forward``, ``move_backward`` 10 cm, ``move_toward_head``, ``move_toward_chest``,
``move_toward_hip`` 15 cm, and ``no_change``; chained with ``;`` ("move_up;move_left").

Flexible primitives (``--primitives flexible``, the appendix's variant): each command carries its
own distance in metres after a colon, ``move_up:0.12``; a command without one keeps its fixed
distance. Distances are clamped to [0, ``MAX_DISTANCE``].
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import get_args

from harmon.choices import Primitives

PRIMITIVE_MODES: tuple[str, ...] = get_args(Primitives)

# command -> default distance [m]
DISTANCES: dict[str, float] = {
    "no_change": 0.0,
    "move_up": 0.20,
    "move_down": 0.20,
    "move_left": 0.20,
    "move_right": 0.20,
    "move_forward": 0.10,
    "move_backward": 0.10,
    "move_toward_head": 0.15,
    "move_toward_chest": 0.15,
    "move_toward_hip": 0.15,
}
DESCRIPTIONS: dict[str, str] = {
    "no_change": "keep the wrist where it is",
    "move_up": "raise the wrist (world up)",
    "move_down": "lower the wrist (world down)",
    "move_left": "move the wrist to the robot's left",
    "move_right": "move the wrist to the robot's right",
    "move_forward": "move the wrist forward, away from the robot's front",
    "move_backward": "move the wrist backward, toward the robot's back",
    "move_toward_head": "move the wrist toward the robot's head",
    "move_toward_chest": "move the wrist toward the robot's chest",
    "move_toward_hip": "move the wrist toward the hip on the same side",
}
MAX_DISTANCE = 0.30  # [m] largest distance one flexible command may ask for

_ONE = re.compile(r"^([a-z][a-z_\- ]*?)\s*(?:[:=(]\s*|\s+)?(-?\d+(?:\.\d+)?)?\s*(cm|m)?\s*\)?$")


@dataclass(frozen=True)
class Command:
    name: str  # a key of DISTANCES
    distance: float  # [m] how far this command moves the wrist

    def text(self, primitives: Primitives) -> str:
        if primitives == "flexible" and self.name != "no_change":
            return f"{self.name}:{self.distance:.3g}"
        return self.name


def parse_commands(text: str, primitives: Primitives = "fixed") -> tuple[Command, ...]:
    """Commands of one wrist, e.g. ``"move_up;move_left"``; raises ``ValueError`` naming the bad one.

    With fixed primitives a distance written after a command is ignored (the fixed one applies).
    An empty text means ``no_change``.
    """
    out: list[Command] = []
    for part in str(text).replace(",", ";").split(";"):
        if not part.strip():
            continue
        match = _ONE.match(part.strip().lower())
        name = re.sub(r"[\s\-]+", "_", match.group(1).strip()) if match else ""
        if name not in DISTANCES:
            valid = ", ".join(DISTANCES)
            raise ValueError(f"unknown command {part.strip()!r}; valid: {valid}")
        assert match is not None  # a known name came from the match
        number, unit = match.group(2), match.group(3)
        distance = DISTANCES[name]
        if primitives == "flexible" and number is not None and name != "no_change":
            value = float(number) / (100.0 if unit == "cm" else 1.0)
            distance = min(max(value, 0.0), MAX_DISTANCE)
        out.append(Command(name, distance))
    moving = tuple(c for c in out if c.name != "no_change")
    return moving or (Command("no_change", 0.0),)


def format_commands(commands: tuple[Command, ...], primitives: Primitives = "fixed") -> str:
    return ";".join(c.text(primitives) for c in commands) or "no_change"


def command_list(primitives: Primitives) -> str:
    """The command menu shown to the adjust agent."""
    lines = []
    for name, distance in DISTANCES.items():
        if name == "no_change":
            lines.append(f"- no_change: {DESCRIPTIONS[name]}")
        elif primitives == "flexible":
            lines.append(
                f"- {name}:D: {DESCRIPTIONS[name]} by D metres, 0 < D <= {MAX_DISTANCE:g} (typical {distance:g})"
            )
        else:
            lines.append(f"- {name}: {DESCRIPTIONS[name]} by {100 * distance:.0f} cm")
    return "\n".join(lines)
