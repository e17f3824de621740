"""Modifiers of recognised phrases: sides, directions, counts, distances, angles, speed and size."""

from __future__ import annotations

from typing import Any

from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.clauses import Clause, Item
from harmon.motion.generators.composer.text import Token

SIDE_FIRST = frozenset(
    {
        "wave",
        "punch",
        "kick",
        "salute",
        "throw",
        "lift_leg",
        "stomp",
        "raise",
        "show_hand",
        "high_five",
        "handshake",
        "hands_on",
        "catch",
        "lunge",
        "pick_up",
        "put_down",
        "drink",
        "phone",
        "wipe",
        "stir",
        "swing",
        "clap",
        "spread",
        "cross_arms",
        "reach",
    }
)


def attach_modifiers(clause: Clause) -> None:
    """Read side, direction, count, distance, angle, speed... and give each to the phrase it belongs to."""
    toks = clause.tokens
    used = clause.used if len(clause.used) == len(toks) else [False] * len(toks)
    mods: list[tuple[int, str, Any, str | None]] = []  # (pos, field, value, limb)
    n = len(toks)
    i = 0
    while i < n:
        if used[i]:
            i += 1
            continue
        got = _modifier_at(toks, used, i)
        if got is None:
            i += 1
            continue
        width, entries = got
        for k in range(i, min(n, i + width)):
            used[k] = True
        mods += [(i, f, v, limb) for f, v, limb in entries]
        i += width
    for item in clause.items:
        for word in item.matched:
            if word in lx.ARM_WORDS | lx.LEG_WORDS:
                tok = next((t for t in toks if t.lemma == word), None)
                if tok is not None and tok.plural:
                    item.mods.append(("plural", True))
    _attach(clause.items, mods)
    clause.unparsed = _leftovers(toks, used) if clause.items else _whole(toks)


def _whole(toks: list[Token]) -> list[str]:
    """A clause with nothing recognised is reported whole, without its leading subject words."""
    words = [t for t in toks if not t.is_punct]
    while words and (words[0].lemma in lx.STOPWORDS or words[0].lemma in lx.FILLER):
        words.pop(0)
    while words and words[-1].lemma in lx.STOPWORDS:
        words.pop()
    return [" ".join(t.text for t in words)] if words else []


def _modifier_at(toks: list[Token], used: list[bool], i: int) -> tuple[int, list] | None:
    t = toks[i]
    lem = t.lemma
    nxt = toks[i + 1] if i + 1 < len(toks) else None
    nxt2 = toks[i + 2] if i + 2 < len(toks) else None
    if t.number is not None:
        return _number_modifier(t.number, nxt, nxt2)
    if lem in lx.COUNT_WORDS:
        return 1, [("count", lx.COUNT_WORDS[lem], None)]
    if lem == "quarter":
        circle = [("circle", True, None)] if nxt is not None and nxt.lemma == "circle" else []
        return (2 if nxt is not None and nxt.lemma in ("circle", "turn", "rotation") else 1), [
            ("angle", 90.0, None)
        ] + circle
    if lem in ("half", "semicircle") and nxt is not None and nxt.lemma in ("circle", "turn", "rotation", "way", "spin"):
        circle = [("circle", True, None)] if nxt.lemma == "circle" else []
        return 2, [("angle", 180.0, None)] + circle
    if (
        lem in ("full", "complete", "whole", "entire")
        and nxt is not None
        and nxt.lemma in ("circle", "turn", "rotation", "spin", "revolution", "round")
    ):
        return 2, [("angle", 360.0, None), ("circle", True, None)]
    if lem in ("left", "right"):
        return _side_or_direction(toks, i)
    if lem in ("both", "two", "each", "alternately", "alternating", "alternate", "one", "other") and nxt is not None:
        limb = _limb(nxt) or (_limb(nxt2) if nxt2 is not None and nxt.lemma in ("of", "the", "his", "her") else None)
        if limb:
            value = {"one": "one", "other": "other"}.get(lem, lx.SIDES.get(lem, "both"))
            width = 2 if _limb(nxt) else 3
            return width, [("side", value, limb)]
        if lem in ("alternately", "alternating", "alternate"):
            return 1, [("side", "alternate", None)]
    if lem in ("alternately", "alternating"):
        return 1, [("side", "alternate", None)]
    if lem == "from" and nxt is not None:
        j = i + 1
        while j < len(toks) and toks[j].lemma in ("the", "his", "her", "its", "their", "a"):
            j += 1
        if j < len(toks) and toks[j].lemma in ("front", "back", "behind", "left", "right", "side", "rear"):
            src = {"front": "forward", "back": "backward", "behind": "backward", "rear": "backward"}.get(
                toks[j].lemma, toks[j].lemma
            )
            return j - i + 1, [("source", src, None)]
    if lem in ("in", "at", "on") and nxt is not None:
        j = i + 1
        while j < len(toks) and toks[j].lemma in ("the", "his", "her", "its", "their"):
            j += 1
        if j > i + 1 and j < len(toks) and toks[j].lemma in ("back", "front", "chest", "rear"):
            src = "backward" if toks[j].lemma in ("back", "rear") else "forward"
            return j - i + 1, [("source", src, None)]
        if (
            j + 1 < len(toks)
            and toks[j].lemma in ("left", "right")
            and toks[j + 1].lemma in ("shoulder", "side", "arm", "hip")
        ):
            return j - i + 2, [("source", toks[j].lemma, None)]
    if lem in ("in", "on") and nxt is not None and nxt.lemma in ("place", "spot"):
        return 2, [("in_place", True, None)]
    if lem == "in" and nxt is not None and nxt.lemma == "front":
        return 2, [("direction", "forward", None)]
    if lem in lx.DIRECTIONS:
        value = lx.DIRECTIONS[lem]
        if lem in ("back",) and nxt is not None and nxt.lemma in ("to", "into"):
            return 1, [("direction", "backward", None)]
        return 1, [("direction", value, None)]
    if lem in ("horizontally", "horizontal"):
        return 1, [("direction", "side", None)]
    if lem in lx.INTENSIFIERS and nxt is not None and (nxt.lemma in lx.SPEEDS or nxt.lemma in lx.SIZES):
        if nxt.lemma in lx.SPEEDS:
            v = lx.SPEEDS[nxt.lemma]
            return 2, [("speed", v**1.4, None)]
        v = lx.SIZES[nxt.lemma]
        return 2, [("scale", v**1.4, None)]
    if lem in lx.SPEEDS:
        return 1, [("speed", lx.SPEEDS[lem], None)]
    if lem in lx.SIZES:
        return 1, [("scale", lx.SIZES[lem], None)]
    if lem in lx.ARM_WORDS or lem in lx.LEG_WORDS:
        return 1, [("limb", "arm" if lem in lx.ARM_WORDS else "leg", None)] + (
            [("plural", True, _limb(t))] if t.plural else []
        )
    if lem in lx.BODY_PARTS:
        return 1, [("target", lem, None)]
    if lem in ("table", "window", "wall", "desk", "floor", "ground", "shelf", "counter"):
        return 1, [("target", {"desk": "table", "counter": "table", "shelf": "table"}.get(lem, lem), None)]
    if lem in ("drunk", "drunken", "intoxicated", "dizzy", "tired", "exhausted", "injured", "hurt", "old"):
        return 1, [("speed", 0.7, None)]
    if lem in ("stair", "staircase", "stairs", "hill", "slope", "ramp", "platform", "stool", "step_up"):
        return 1, [("style", "climb", None)]
    return None


def _number_modifier(value: float, nxt: Token | None, nxt2: Token | None) -> tuple[int, list]:
    unit = nxt.lemma if nxt is not None else ""
    if unit in lx.STEP_NOUNS:
        return 2, [("steps", int(round(max(value, 1))), None)]
    if unit in lx.DISTANCE_UNITS:
        return 2, [("distance", value * lx.DISTANCE_UNITS[unit], None)]
    if unit == "degree":
        return 2, [("angle", value, None)]
    if unit in lx.SECONDS:
        return 2, [("hold", value, None)]
    if unit == "time":
        return 2, [("count", int(round(value)), None)]
    if unit in ("circle", "lap", "round", "rotation", "revolution", "loop"):
        return 2, [("angle", 360.0 * value, None), ("circle", True, None)]
    if unit == "quarter":
        return 2, [("angle", 90.0 * value, None)]
    if unit in lx.COUNT_NOUNS:
        return 2, [("count", int(round(value)), None)]
    if unit in lx.ARM_WORDS or unit in lx.LEG_WORDS:
        side = "both" if value >= 2 else "one"
        return 2, [("side", side, "arm" if unit in lx.ARM_WORDS else "leg")]
    if nxt is not None and nxt2 is not None and nxt2.lemma in lx.STEP_NOUNS and nxt.lemma not in lx.NOUNS:
        return 3, [("steps", int(round(max(value, 1))), None)]
    if value >= 20:
        return 1, [("angle", value, None)]
    return 1, [("count", int(round(value)), None)]


def _limb(tok: Token | None) -> str | None:
    if tok is None:
        return None
    if tok.lemma in lx.ARM_WORDS:
        return "arm"
    if tok.lemma in lx.LEG_WORDS:
        return "leg"
    return None


def _side_or_direction(toks: list[Token], i: int) -> tuple[int, list]:
    lem = toks[i].lemma
    for k in (1, 2):
        if i + k < len(toks):
            limb = _limb(toks[i + k])
            if limb and all(
                toks[j].lemma in ("hand", "arm", "leg", "foot", "and", "the", "his", "her") for j in range(i + 1, i + k)
            ):
                return k + 1, [("side", lem, limb)]
            if toks[i + k].lemma == "side" and k == 1:
                return 2, [("direction", lem, None)]
    before = [t.lemma for t in toks[max(0, i - 3) : i]]
    if before[-1:] in (["with"], ["using"]) or before[-2:-1] == ["with"]:
        return 1, [("side", lem, None)]
    if before[-1:] in (["to"], ["toward"], ["towards"]) or before[-2:-1] in (["to"], ["toward"], ["towards"]):
        return 1, [("direction", lem, None)]
    return 1, [("either", lem, None)]


def _attach(items: list[Item], mods: list[tuple[int, str, Any, str | None]]) -> None:
    live = [it for it in items if not it.negated]
    if not live:
        return
    for pos, fld, value, limb in mods:
        target = _choose(live, pos, fld, limb)
        if fld == "either":
            fld = "side" if target.kind in SIDE_FIRST or target.family == "hand" else "direction"
        target.mods.append((fld, value))
        if limb and fld == "side":
            target.mods.append(("limb", limb))


def _choose(items: list[Item], pos: int, fld: str, limb: str | None) -> Item:
    def fits(it: Item) -> bool:
        if limb == "arm":
            return it.family in ("arms", "hand") or it.kind in ("jump",)
        if limb == "leg":
            return it.family in ("legs", "travel", "body")
        if fld in ("steps", "distance", "in_place", "circle"):
            return it.family in ("travel", "legs") and not it.weak
        if fld == "source":
            return it.kind in ("pushed", "stumble")
        if fld in ("direction", "either"):
            return it.family != "hand"
        return True

    pool = [it for it in items if fits(it)] or items
    before = [it for it in pool if it.pos <= pos]
    if before:
        return before[-1]
    return min(pool, key=lambda it: it.pos)


def _leftovers(toks: list[Token], used: list[bool]) -> list[str]:
    phrases: list[str] = []
    run: list[str] = []
    for tok, u in zip(toks, used, strict=True):
        content = (
            not u
            and not tok.is_punct
            and tok.number is None
            and tok.lemma not in lx.STOPWORDS
            and tok.lemma not in lx.FILLER
        )
        if content:
            run.append(tok.text)
        elif run and (u or tok.is_punct or tok.lemma not in lx.STOPWORDS):
            phrases.append(" ".join(run))
            run = []
    if run:
        phrases.append(" ".join(run))
    return phrases
