"""Recognised phrases to untimed plan entries: actions with their side, direction, count, angle...

Each clause becomes a list of entries (``Action``, ``HeadCue`` or ``HandCue`` with zero times), each
phrase resolved by its kind's record (``kinds/``); the scheduler decides which run together and when.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from harmon.cues import HandCue, HeadCue
from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.clauses import Clause, Item
from harmon.motion.generators.composer.kinds import kind_of
from harmon.motion.generators.composer.params import Params
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.words import CLOCKWISE, PATH_DIRECTIONS

Entry = Action | HeadCue | HandCue
CIRCLING = "walk"  # a clause naming only a circle ("in a circle, clockwise") walks it


@dataclass
class Interpreted:
    """One clause after interpretation."""

    relation: str
    entries: list[tuple[Entry, Item]]
    unparsed: list[str]
    repeat: bool = False
    text: str = ""


def interpret(clauses: list[Clause], metre: float = 1.0) -> list[Interpreted]:
    """Plan entries of each clause; a distance said in metres becomes ``metre`` times as many of the body's."""
    out = []
    last_side: str | None = None
    for clause in clauses:
        entries: list[tuple[Entry, Item]] = []
        items = [it for it in clause.items if not it.negated]
        strong = [it for it in items if not it.weak]
        arm_items = [it for it in items if it.family == "arms"]
        for item in items:
            if item.weak and (strong or _weak_travel_rejected(item, clause)):
                continue
            if item.family == "hand" and arm_items:
                item.fixed = {k: v for k, v in item.fixed.items() if k != "show"}
                if not any(k == "side" for k, _ in item.mods):
                    item.mods += [(k, v) for k, v in arm_items[0].mods if k in ("side", "plural")]
            for entry in _entries(item, Params.of(item).in_body(metre), last_side):
                entries.append((entry, item))
                side = getattr(entry, "side", None)
                if side in ("left", "right"):
                    last_side = side
        if not items and any(t.lemma == "circle" for t in clause.tokens):
            sign = _circle_sign(clause)
            walk = Action(kind=CIRCLING, direction="circle", angle=sign * 360.0, phrase=clause.text)
            entries.append((walk, Item(kind=CIRCLING, family="travel", pos=0, words=[], fixed={}, matched=[])))
        out.append(Interpreted(clause.relation, entries, clause.unparsed, clause.repeat, clause.text))
    return out


def _weak_travel_rejected(item: Item, clause: Clause) -> bool:
    """ "moves his arms" is not walking: a weak travel verb needs a direction, distance or steps."""
    if not kind_of(item.kind).plain_gait:
        return False
    p = Params.of(item)
    dirs = p.dirs + [item.fixed.get("direction", "")]
    travel = any(d in PATH_DIRECTIONS for d in dirs) or p.steps or p.distance or p.circle
    arms = any(t.lemma in lx.ARM_WORDS for t in clause.tokens)
    return not travel or arms


def _circle_sign(clause: Clause) -> float:
    words = {t.lemma for t in clause.tokens}
    return -1.0 if words & CLOCKWISE and "counterclockwise" not in words else 1.0


def _entries(item: Item, p: Params, last_side: str | None) -> list[Entry]:
    kind = kind_of(item.kind)
    phrase = " ".join(item.words)
    entries = [replace(e, phrase=phrase) for e in kind.resolve(kind, item, p, last_side)]
    cue = item.fixed.get("cue")
    actions = [e for e in entries if isinstance(e, Action)]
    if cue and actions:
        side = actions[0].side if actions[0].side in ("left", "right", "both") else "right"
        entries.append(HandCue(gesture=cue, side=side, phrase=phrase))
    return entries
