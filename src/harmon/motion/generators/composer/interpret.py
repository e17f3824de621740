"""Recognised phrases to untimed plan entries: actions with their side, direction, count, angle...

Each clause becomes a list of entries (``Action``, ``HeadCue`` or ``HandCue`` with zero times);
the scheduler decides which run together and when.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.clauses import Clause, Item
from harmon.motion.generators.composer.params import Params
from harmon.motion.generators.composer.plan import Action, HandCue, HeadCue
from harmon.motion.generators.composer.resolve import RESOLVERS, generic

Entry = Action | HeadCue | HandCue
TRAVEL_DIRS = (
    "forward",
    "backward",
    "left",
    "right",
    "side",
    "diagonal",
    "circle",
    "around",
    "curve",
    "clockwise",
    "counterclockwise",
    "back_and_forth",
    "left_and_right",
)


@dataclass
class Interpreted:
    """One clause after interpretation."""

    relation: str
    entries: list[tuple[Entry, Item]]
    unparsed: list[str]
    repeat: bool = False
    text: str = ""


def interpret(clauses: list[Clause]) -> list[Interpreted]:
    out = []
    last_side: str | None = None
    for clause in clauses:
        entries: list[tuple[Entry, Item]] = []
        items = [it for it in clause.items if not it.negated]
        strong = [it for it in items if not it.weak]
        arm_items = [it for it in items if it.family == "arms"]
        for item in items:
            if item.weak and (strong or _weak_walk_rejected(item, clause)):
                continue
            if item.family == "hand" and arm_items:
                item.fixed = {k: v for k, v in item.fixed.items() if k != "show"}
                if not any(k == "side" for k, _ in item.mods):
                    item.mods += [(k, v) for k, v in arm_items[0].mods if k in ("side", "plural")]
            for entry in _entries(item, Params.of(item), last_side):
                entries.append((entry, item))
                side = getattr(entry, "side", None)
                if side in ("left", "right"):
                    last_side = side
        if not items and _circling(clause):
            entries.append(
                (
                    Action(kind="walk", direction="circle", angle=_circle_sign(clause) * 360.0, phrase=clause.text),
                    _dummy(clause),
                )
            )
        out.append(Interpreted(clause.relation, entries, clause.unparsed, clause.repeat, clause.text))
    return out


def _weak_walk_rejected(item: Item, clause: Clause) -> bool:
    """ "moves his arms" is not walking: a weak travel verb needs a direction, distance or steps."""
    if item.kind != "walk":
        return False
    m = Params.of(item)
    dirs = m.dirs + [item.fixed.get("direction", "")]
    travel = any(d in TRAVEL_DIRS for d in dirs) or m.steps or m.distance or m.circle
    arms = any(t.lemma in lx.ARM_WORDS for t in clause.tokens)
    return not travel or arms


def _circling(clause: Clause) -> bool:
    return any(t.lemma in ("circle", "around") for t in clause.tokens) and any(
        t.lemma in ("circle",) for t in clause.tokens
    )


def _circle_sign(clause: Clause) -> float:
    words = {t.lemma for t in clause.tokens}
    return -1.0 if words & {"clockwise", "right"} and "counterclockwise" not in words else 1.0


def _dummy(clause: Clause) -> Item:
    return Item(kind="walk", pos=0, words=[], fixed={}, matched=[])


def _phrase(item: Item) -> str:
    return " ".join(item.words)


def _entries(item: Item, m: Params, last_side: str | None) -> list[Entry]:
    kind = item.kind
    phrase = _phrase(item)
    if kind.startswith("head:"):
        return [_head(kind[5:], item, m, phrase)]
    if kind.startswith("hand:"):
        return _hand(kind[5:], item, m, phrase, last_side)
    resolver = RESOLVERS.get(kind, generic)
    actions = resolver(kind, item, m, last_side)
    out: list[Entry] = []
    for a in actions:
        out.append(_with_phrase(a, phrase))
    cue = item.fixed.get("cue")
    if cue and actions:
        side = actions[0].side if actions[0].side in ("left", "right", "both") else "right"
        out.append(HandCue(gesture=cue, side=side, phrase=phrase))
    return out


def _with_phrase(a: Action, phrase: str) -> Action:
    return replace(a, phrase=phrase)


# --- head and hands -------------------------------------------------------------------------------------


def _head(kind: str, item: Item, m: Params, phrase: str) -> HeadCue:
    direction = item.fixed.get("direction")
    if kind == "look":
        d = m.first_dir("left", "right", "up", "down", "around", "backward", "side")
        if direction is None or (d and direction not in ("around", "back")):
            direction = {"backward": "back", "side": "left"}.get(d or "", d) if d else direction
        direction = direction or "around"
        if "left_and_right" in m.dirs:
            direction = "around"
    elif kind == "tilt":
        direction = (
            m.first_dir("left", "right") or (m.side(None) if m.side(None) in ("left", "right") else None) or "right"
        )
    return HeadCue(kind=kind, direction=direction, count=m.count, phrase=phrase)


def _hand(gesture: str, item: Item, m: Params, phrase: str, last_side: str | None) -> list[Entry]:
    side = m.side("right", last_side) or "right"
    count = m.count if gesture == "count" else None
    out: list[Entry] = [HandCue(gesture=gesture, side=side, count=count, phrase=phrase)]
    if item.fixed.get("show"):
        out.append(Action(kind="show_hand", side=side, hold=m.hold, phrase=phrase))
    return out
