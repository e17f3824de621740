"""The parameters one recognised phrase was given: its modifiers and fixed values, gathered into typed fields."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from harmon.motion.generators.composer.clauses import Item


@dataclass
class Params:
    """The modifiers of one phrase, gathered (speed and scale include the phrase's fixed factors)."""

    sides: list[str] = field(default_factory=list)
    dirs: list[str] = field(default_factory=list)
    count: int | None = None
    times: float | None = None  # "one and a half times": the count as said (circles walked)
    steps: int | None = None
    distance: float | None = None  # [m]
    size: float | None = None  # [m] across the path ("3 meters wide", "a radius of 1 meter": 2)
    angle: float | None = None
    speed: float = 1.0
    scale: float = 1.0
    hold: float | None = None
    target: str | None = None
    style: str | None = None
    source: str | None = None
    in_place: bool = False
    plural: bool = False
    circle: bool = False
    back: bool = False  # the word "back": back where the body came from, after travelling
    limb: str | None = None

    @classmethod
    def of(cls, item: Item) -> Params:
        m = cls()
        for key, value in item.mods:
            if key == "side":
                m.sides.append(value)
            elif key == "direction":
                m.dirs.append(value)
            elif key == "speed":
                m.speed *= float(value)
            elif key == "scale":
                m.scale *= float(value)
            elif key in ("count", "times", "steps", "distance", "size", "angle", "hold", "target", "style", "source"):
                if getattr(m, key) is None:
                    setattr(m, key, value)
            elif key == "limb" and m.limb is None:
                m.limb = value
            elif key in ("in_place", "plural", "circle", "back"):
                setattr(m, key, True)
        fixed = item.fixed
        if "speed" in fixed:
            m.speed *= float(fixed["speed"])
        if "scale" in fixed:
            m.scale *= float(fixed["scale"])
        m.speed = float(min(max(m.speed, 0.4), 2.0))
        m.scale = float(min(max(m.scale, 0.4), 1.8))
        return m

    def in_body(self, metre: float) -> Params:
        """These parameters with the distance and size said (metres on the robot) in metres of the body."""
        if self.distance is not None:
            self.distance = float(self.distance) * metre
        if self.size is not None:
            self.size = float(self.size) * metre
        return self

    def side(self, default: str | None, previous: str | None = None) -> str | None:
        named = set(self.sides)
        if "other" in named and previous in ("left", "right"):
            named.discard("other")
            named.add("left" if previous == "right" else "right")
        if {"left", "right"} <= named or "both" in named or "alternate" in named:
            return "both"
        for s in ("left", "right"):
            if s in named:
                return s
        if self.plural and default is not None:
            return "both"
        return default

    def first_dir(self, *allowed: str) -> str | None:
        return next((d for d in self.dirs if d in allowed), None)
