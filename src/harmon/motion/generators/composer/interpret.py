"""Recognised phrases to untimed plan entries: actions with their side, direction, count, angle...

Each clause becomes a list of entries (``Action``, ``HeadCue`` or ``HandCue`` with zero times), each
phrase resolved by its kind's record (``kinds/``); the scheduler decides which run together and when.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from harmon.cues import HandCue, HeadCue
from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.clauses import Clause, Item
from harmon.motion.generators.composer.kinds import kind_of
from harmon.motion.generators.composer.modifiers import attach_modifiers
from harmon.motion.generators.composer.params import Params
from harmon.motion.generators.composer.plan import Action, Reading
from harmon.motion.generators.composer.words import PATH_DIRECTIONS

Entry = Action | HeadCue | HandCue
CIRCLING = "walk"  # a clause naming only a path ("in a circle, clockwise") walks it
PATH_SHAPES = frozenset({"circle", "zigzag", "figure_eight", "spiral"})  # lemmas naming a path on their own
SHAPED_PATHS = frozenset({"circle", "zigzag", "figure_eight", "spiral"})  # directions only a walk follows


@dataclass
class Interpreted:
    """One clause after interpretation."""

    relation: str
    entries: list[tuple[Entry, Item]]
    unparsed: list[str]
    repeat: bool = False
    text: str = ""
    readings: list[Reading] = field(default_factory=list)  # its phrases, numbered over the whole text
    first_ref: int = 0  # the number of its first phrase
    notes: list[str] = field(default_factory=list)  # what of its phrases' modifiers is not done


def interpret(clauses: list[Clause], metre: float = 1.0) -> list[Interpreted]:
    """Plan entries of each clause; a distance said in metres becomes ``metre`` times as many of the body's.

    Every recognised phrase becomes a ``Reading`` numbered over the text; the entries it gives name it
    in their ``refs``. A weak phrase beside a strong one ("goes walking") is part of the strong one's.
    """
    out = []
    last_side: str | None = None
    ref = 0
    for clause in clauses:
        entries: list[tuple[Entry, Item]] = []
        readings: list[Reading] = []
        notes: list[str] = []
        strong = [it for it in clause.items if not it.weak and not it.negated]
        arm_items = [it for it in strong if it.family == "arms"]
        for item in clause.items:
            if item.weak and strong and not item.negated:
                continue
            item.ref = ref + len(readings)
            readings.append(Reading(words=_words(clause, item), kind=item.kind, negated=item.negated))
            if item.negated or (item.weak and _weak_travel_rejected(item, clause)):
                continue
            if item.family == "hand" and arm_items:
                item.fixed = {k: v for k, v in item.fixed.items() if k != "show"}
                if not any(k == "side" for k, _ in item.mods):
                    item.mods += [(k, v) for k, v in arm_items[0].mods if k in ("side", "plural")]
            p = Params.of(item).in_body(metre)
            made = _entries(item, p, last_side)
            notes += _left_out(item, p, made, readings[-1].words)
            for entry in made:
                entries.append((entry, item))
                side = getattr(entry, "side", None)
                if side in ("left", "right"):
                    last_side = side
        unparsed = clause.unparsed
        if not strong and not entries and any(t.lemma in PATH_SHAPES for t in clause.tokens):
            walk, unparsed = _path_alone(clause, ref + len(readings), metre)
            entries.append(walk)
            readings.append(Reading(words=clause.text.replace("_", " "), kind=CIRCLING))
        out.append(Interpreted(clause.relation, entries, unparsed, clause.repeat, clause.text, readings, ref, notes))
        ref += len(readings)
    return out


def _left_out(item: Item, p: Params, made: list[Entry], words: str) -> list[str]:
    """Notes for the modifiers a phrase was given that its kind cannot do: a path shape for anything
    but walking ("jumps in a zigzag": not done: zigzag path), a count nothing repeats."""
    kind = kind_of(item.kind)
    notes = []
    for shape in dict.fromkeys(d for d in p.dirs if d in SHAPED_PATHS):
        if kind.path != "gait" and not (shape == "circle" and kind.path == "turn"):
            notes.append(f'not done: {shape.replace("_", " ")} path ("{words}")')
    counted = any(getattr(e, "count", None) is not None for e in made) or kind.path is not None
    if p.count is not None and p.count > 1 and not counted and "count" not in kind.takes:
        notes.append(f'not done: {p.count} times ("{words}")')
    return notes


def _words(clause: Clause, item: Item) -> str:
    """The phrase's words and its modifiers' words, in the order written."""
    spans = sorted(k for k in set(item.spans) if 0 <= k < len(clause.tokens))
    words = " ".join(clause.tokens[k].text for k in spans) or " ".join(item.words)
    return words.replace("_", " ")


def _path_alone(clause: Clause, ref: int, metre: float) -> tuple[tuple[Entry, Item], list[str]]:
    """A clause naming only a path ("in a circle, clockwise", "zigzags for five meters") walks it, with
    the clause's modifiers."""
    item = Item(kind=CIRCLING, family="travel", pos=0, words=[], fixed={}, matched=[], ref=ref)
    alone = Clause(clause.tokens, clause.relation, items=[item])
    attach_modifiers(alone)
    if not any(k == "direction" and v in PATH_DIRECTIONS - {"left", "right"} for k, v in item.mods):
        item.mods.append(("direction", "circle"))
    walks = [e for e in _entries(item, Params.of(item).in_body(metre), None) if isinstance(e, Action)]
    return (replace(walks[0], phrase=clause.text), item), alone.unparsed


def _weak_travel_rejected(item: Item, clause: Clause) -> bool:
    """ "moves his arms" is not walking: a weak travel verb needs a direction, distance or steps."""
    if not kind_of(item.kind).plain_gait:
        return False
    p = Params.of(item)
    dirs = p.dirs + [item.fixed.get("direction", "")]
    travel = any(d in PATH_DIRECTIONS for d in dirs) or p.steps or p.distance or p.circle
    arms = any(t.lemma in lx.ARM_WORDS for t in clause.tokens)
    return not travel or arms


def _entries(item: Item, p: Params, last_side: str | None) -> list[Entry]:
    kind = kind_of(item.kind)
    phrase = " ".join(item.words)
    refs = (item.ref,) if item.ref >= 0 else ()
    entries = [replace(e, phrase=phrase, refs=refs) for e in kind.resolve(kind, item, p, last_side)]
    cue = item.fixed.get("cue")
    actions = [e for e in entries if isinstance(e, Action)]
    if cue and actions:
        side = actions[0].side if actions[0].side in ("left", "right", "both") else "right"
        entries.append(HandCue(gesture=cue, side=side, phrase=phrase, refs=refs))
    return entries
