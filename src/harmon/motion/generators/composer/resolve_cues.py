"""Resolving head and finger phrases into cues for the editing stage (and a hand shown in front of the
chest, so that a finger gesture can be seen)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.cues import HandCue, HeadCue
from harmon.motion.generators.composer.kinds.record import Kind
from harmon.motion.generators.composer.params import Params
from harmon.motion.generators.composer.plan import Action

if TYPE_CHECKING:
    from harmon.motion.generators.composer.clauses import Item

SHOW_KIND = "show_hand"
LOOKS = ("left", "right", "up", "down", "around", "backward", "side")
LOOK_ALIASES = {"backward": "back", "side": "left"}


def look(kind: Kind, item: Item, p: Params, previous: str | None) -> list[HeadCue]:
    """Looking a way: the direction named wins over the phrase's own, except "around" and "back"."""
    direction = item.fixed.get("direction")
    d = p.first_dir(*LOOKS)
    if direction is None or (d and direction not in ("around", "back")):
        direction = LOOK_ALIASES.get(d or "", d) if d else direction
    direction = direction or "around"
    if "left_and_right" in p.dirs:
        direction = "around"
    return [HeadCue(kind=kind.cue, direction=direction, count=p.count)]


def tilt(kind: Kind, item: Item, p: Params, previous: str | None) -> list[HeadCue]:
    """Tilting the head toward a side (the right unless named)."""
    side = p.side(None)
    direction = p.first_dir("left", "right") or (side if side in ("left", "right") else None) or "right"
    return [HeadCue(kind=kind.cue, direction=direction, count=p.count)]


def head_cue(kind: Kind, item: Item, p: Params, previous: str | None) -> list[HeadCue]:
    """A nod or a shake, with its count."""
    return [HeadCue(kind=kind.cue, direction=item.fixed.get("direction"), count=p.count)]


def finger_cue(kind: Kind, item: Item, p: Params, previous: str | None) -> list[HandCue | Action]:
    """A finger gesture on the hand named (the right unless told), shown in front of the chest when the
    phrase says to show it and no arm action holds the hand."""
    side = p.side(kind.side, previous) or kind.side or "right"
    count = p.count if "count" in kind.takes else None
    out: list[HandCue | Action] = [HandCue(gesture=kind.cue, side=side, count=count)]
    if item.fixed.get("show"):
        out.append(Action(kind=SHOW_KIND, side=side, hold=p.hold))
    return out
