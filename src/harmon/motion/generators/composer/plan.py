"""The motion plan: what the composer understood, as a typed, JSON-serialisable timeline.

A plan is built by the parser (what to do) and the scheduler (when), and read by the synthesiser
(how). ``MotionPlan.to_dict()`` is what ``plan.json`` holds; ``MotionPlan.from_dict`` reads it back.

Conventions: times in seconds from the first frame; ``angle`` in degrees, positive to the left
(counter-clockwise seen from above); ``distance`` in metres; ``speed`` and ``scale`` are factors
around 1 (normal tempo, normal size). Head and hand cues are ``harmon.cues`` values (head angles in
the head agent's convention: pitch + looks down, yaw + looks left, roll + tilts toward the right
shoulder); the editing stage receives them.
"""

from __future__ import annotations

import numbers
from dataclasses import asdict, dataclass, field, fields
from typing import Any

from harmon.cues import HandCue, HeadCue, MotionCues
from harmon.errors import InputError

__all__ = ["SCHEMA", "Action", "HandCue", "HeadCue", "MotionPlan"]

SCHEMA = "harmon.motion_plan/1"
SIDES = ("left", "right", "both")


@dataclass(frozen=True)
class Action:
    """One body action on the timeline."""

    kind: str  # e.g. "walk", "wave", "squat": a record of kinds/
    start: float = 0.0  # [s]
    end: float = 0.0  # [s]
    track: int = 0  # 0: main timeline; 1, 2, ...: actions running at the same time as track 0
    side: str | None = None  # "left" | "right" | "both": the limb that moves
    direction: str | None = None  # "forward" | "backward" | "left" | "right" | "up" | "down" | "side" ...
    count: int | None = None  # repetitions (waves, claps, jumps, ...)
    distance: float | None = None  # [m] travel of locomotion
    steps: int | None = None  # number of steps of locomotion
    angle: float | None = None  # [deg] turn or arc, + = to the left
    speed: float = 1.0  # tempo factor (0.7 slow ... 1.4 fast)
    scale: float = 1.0  # size factor (0.6 small ... 1.4 big / deep / high)
    target: str | None = None  # body part or place: "head", "hips", "face", "floor", ...
    style: str | None = None  # variant: gait "jog", dance "waltz", instrument "guitar", ...
    hold: float | None = None  # [s] requested hold ("for 3 seconds")
    phrase: str = ""  # the words it came from

    @property
    def duration(self) -> float:
        return self.end - self.start


@dataclass(frozen=True)
class MotionPlan:
    """Everything the composer understood about a description, on one timeline."""

    text: str
    duration: float  # [s] length of the motion
    actions: tuple[Action, ...] = ()
    head: tuple[HeadCue, ...] = ()
    hands: tuple[HandCue, ...] = ()
    unparsed: tuple[str, ...] = ()  # phrases of the text that were not used
    idle: bool = False  # True when nothing was understood: the motion is an idle stance
    fit: str = "natural"  # how the timeline met the requested duration: natural/stretched/padded/compressed/trimmed
    notes: tuple[str, ...] = ()
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    def to_dict(self) -> dict[str, Any]:
        return {
            "schema": SCHEMA,
            "text": self.text,
            "duration": round(self.duration, 4),
            "idle": self.idle,
            "fit": self.fit,
            "actions": [_clean(asdict(a)) for a in self.actions],
            "head": [_clean(asdict(c)) for c in self.head],
            "hands": [_clean(asdict(c)) for c in self.hands],
            "unparsed": list(self.unparsed),
            "notes": list(self.notes),
            **({"extra": dict(self.extra)} if self.extra else {}),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> MotionPlan:
        if not isinstance(data, dict) or data.get("schema") != SCHEMA:
            raise InputError("motion plan", f"expected a dict with schema {SCHEMA!r}")
        try:
            return cls(
                text=str(data["text"]),
                duration=float(data["duration"]),
                actions=tuple(_build(Action, a) for a in data.get("actions", ())),
                head=tuple(_build(HeadCue, c) for c in data.get("head", ())),
                hands=tuple(_build(HandCue, c) for c in data.get("hands", ())),
                unparsed=tuple(str(p) for p in data.get("unparsed", ())),
                idle=bool(data.get("idle", False)),
                fit=str(data.get("fit", "natural")),
                notes=tuple(str(n) for n in data.get("notes", ())),
                extra=dict(data.get("extra", {})),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError("motion plan", f"malformed: {exc}") from None

    def cues(self) -> MotionCues:
        """The head and hand cues, for the editing stage, and the body's own contacts, for retargeting."""
        from harmon.motion.generators.composer.contacts import contact_cues

        return MotionCues(duration=self.duration, head=self.head, hands=self.hands, contacts=contact_cues(self.actions))

    def kinds(self) -> tuple[str, ...]:
        """The action kinds on the timeline, in order."""
        return tuple(a.kind for a in self.actions)


def _clean(values: dict[str, Any]) -> dict[str, Any]:
    """Drop unset optional fields and round times so plan.json stays readable."""
    out: dict[str, Any] = {}
    for key, value in values.items():
        if value is None or value == "":
            continue
        if isinstance(value, numbers.Integral) and not isinstance(value, bool):
            value = int(value)
        elif isinstance(value, numbers.Real) and not isinstance(value, bool):
            value = round(float(value), 4)
        out[key] = value
    return out


def _build(cls: type, data: dict[str, Any]) -> Any:
    names = {f.name for f in fields(cls)}
    unknown = set(data) - names
    if unknown:
        raise ValueError(f"unknown {cls.__name__} fields {sorted(unknown)}")
    return cls(**data)
