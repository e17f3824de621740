"""The motion plan: what the composer understood, as a typed, JSON-serialisable timeline.

A plan is built by the parser (what to do) and the scheduler (when), and read by the synthesiser
(how). ``MotionPlan.to_dict()`` is what ``plan.json`` holds; ``MotionPlan.from_dict`` reads it back.

Conventions: times in seconds from the first frame; ``angle`` in degrees, positive to the left
(counter-clockwise seen from above); ``distance`` and ``size`` in metres of the composer's body
(``MotionPlan.metre`` of them make a metre on the robot the plan is for); ``speed`` and ``scale`` are factors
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

__all__ = ["SCHEMA", "Action", "HandCue", "HeadCue", "MotionPlan", "Reading"]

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
    distance: float | None = None  # [m] travel of locomotion (a zigzag: the way gained)
    size: float | None = None  # [m] across a path: circle or spiral diameter, figure-eight length, zigzag width
    steps: int | None = None  # number of steps of locomotion
    angle: float | None = None  # [deg] turn or arc, + = to the left
    speed: float = 1.0  # tempo factor (0.7 slow ... 1.4 fast)
    scale: float = 1.0  # size factor (0.6 small ... 1.4 big / deep / high)
    target: str | None = None  # body part or place: "head", "hips", "face", "floor", ...
    style: str | None = None  # variant: gait "jog", dance "waltz", instrument "guitar", ...
    hold: float | None = None  # [s] requested hold ("for 3 seconds")
    phrase: str = ""  # the words it came from
    refs: tuple[int, ...] = ()  # the phrases of the text it realises (indices into ``MotionPlan.reading``)

    @property
    def duration(self) -> float:
        return self.end - self.start


@dataclass(frozen=True)
class Reading:
    """One phrase of the text and what became of it: the plan entries whose ``refs`` name it realise it;
    a phrase realised by none says why in ``note``."""

    words: str  # the phrase with the words of its modifiers, as read ("walks forward 3 meters")
    kind: str = ""  # the kind it was read as ("walk", "head:nod"); "" for words not understood
    negated: bool = False  # "without moving the arms": read, and left out as the text says
    note: str = ""  # why nothing realises it ("not understood", "not done: ...")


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
    metre: float = 1.0  # the body's metres making one metre on the robot (a distance said is drawn this much longer)
    reading: tuple[Reading, ...] = ()  # every phrase of the text, in order, and what realises it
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
            "metre": round(self.metre, 4),
            "reading": [self._reading(k) for k in range(len(self.reading))],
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
                metre=float(data.get("metre", 1.0)),
                reading=tuple(_build(Reading, _reading_fields(r)) for r in data.get("reading", ())),
                extra=dict(data.get("extra", {})),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError("motion plan", f"malformed: {exc}") from None

    def realising(self, ref: int) -> list[str]:
        """The plan entries realising phrase ``ref``, as "actions/2", "head/0", "hands/1"."""
        out = [f"actions/{k}" for k, a in enumerate(self.actions) if ref in a.refs]
        out += [f"head/{k}" for k, c in enumerate(self.head) if ref in c.refs]
        out += [f"hands/{k}" for k, h in enumerate(self.hands) if ref in h.refs]
        return out

    def _reading(self, ref: int) -> dict[str, Any]:
        r = self.reading[ref]
        out: dict[str, Any] = {"words": r.words, "items": self.realising(ref)}
        out.update({k: v for k, v in (("kind", r.kind), ("negated", r.negated), ("note", r.note)) if v})
        return out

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
        if value is None or value == "" or (isinstance(value, tuple) and not value):
            continue
        if isinstance(value, numbers.Integral) and not isinstance(value, bool):
            value = int(value)
        elif isinstance(value, numbers.Real) and not isinstance(value, bool):
            value = round(float(value), 4)
        elif isinstance(value, tuple):
            value = list(value)
        out[key] = value
    return out


def _reading_fields(data: dict[str, Any]) -> dict[str, Any]:
    """A reading's fields as written (its ``items`` follow from the entries' ``refs``)."""
    return {k: v for k, v in data.items() if k != "items"}


def _build(cls: type, data: dict[str, Any]) -> Any:
    names = {f.name for f in fields(cls)}
    unknown = set(data) - names
    if unknown:
        raise ValueError(f"unknown {cls.__name__} fields {sorted(unknown)}")
    values = {k: tuple(v) if k == "refs" else v for k, v in data.items()}
    return cls(**values)
