"""Modifiers of recognised phrases: sides, directions, counts, distances, angles, speed and size.

Each modifier is read from the words (see ``words.py``) and given to the phrase it belongs to: the
nearest phrase before it whose record takes it (a leg side to a leg action, a source to being pushed).
"""

from __future__ import annotations

from typing import Any

from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.clauses import Clause, Item
from harmon.motion.generators.composer.grammar import DETERMINERS
from harmon.motion.generators.composer.kinds import kind_of
from harmon.motion.generators.composer.text import Token

Mod = tuple[str, Any, str | None]  # (field, value, limb)
Found = tuple[int, list[Mod]]  # (words used, the modifiers read)
POSSESSIVES = frozenset({"the", "his", "her"})
PATH_SHAPES = frozenset({"zigzag", "figure_eight", "spiral"})  # directions only a walk follows


def attach_modifiers(clause: Clause) -> None:
    """Read side, direction, count, distance, angle, speed... and give each to the phrase it belongs to."""
    toks = clause.tokens
    used = clause.used if len(clause.used) == len(toks) else [False] * len(toks)
    mods: list[tuple[int, int, str, Any, str | None]] = []  # (pos, width, field, value, limb)
    n = len(toks)
    i = 0
    while i < n:
        if used[i]:
            i += 1
            continue
        got = _modifier_at(toks, i)
        if got is None:
            i += 1
            continue
        width, entries = got
        for k in range(i, min(n, i + width)):
            used[k] = True
        mods += [(i, min(width, n - i), f, v, limb) for f, v, limb in entries]
        i += width
    for item in clause.items:
        for word in item.matched:
            if word in (lx.ARM_WORDS | lx.LEG_WORDS) - lx.FINGER_WORDS:  # the fingers are those of one hand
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


def _modifier_at(toks: list[Token], i: int) -> Found | None:
    t = toks[i]
    lem = t.lemma
    nxt = toks[i + 1] if i + 1 < len(toks) else None
    nxt2 = toks[i + 2] if i + 2 < len(toks) else None
    if t.number is not None:
        return _size(toks, i) or _number_modifier(t.number, nxt, nxt2)
    if lem in lx.COUNT_WORDS:
        return 1, [("count", lx.COUNT_WORDS[lem], None)]
    found = _turn_fraction(lem, nxt)
    if found is not None:
        return found
    if lem in ("left", "right"):
        return _side_or_direction(toks, i)
    if lem in lx.SIDE_WORDS and nxt is not None:
        limb = _limb(nxt) or (_limb(nxt2) if nxt2 is not None and nxt.lemma in {"of"} | POSSESSIVES else None)
        if limb:
            value = {"one": "one", "other": "other"}.get(lem, lx.SIDES.get(lem, "both"))
            width = 2 if _limb(nxt) else 3
            return width, [("side", value, limb)]
        if lem in lx.ALTERNATING:
            return 1, [("side", "alternate", None)]
    if lem in lx.ALTERNATING - {"alternate"}:
        return 1, [("side", "alternate", None)]
    found = _source(toks, i)
    if found is not None:
        return found
    if lem in ("in", "on") and nxt is not None and nxt.lemma in lx.IN_PLACE:
        return 2, [("in_place", True, None)]
    if lem == "in" and nxt is not None and nxt.lemma == "front":
        return 2, [("direction", "forward", None)]
    if lem in lx.DIRECTIONS:
        back: list[Mod] = [("back", True, None)] if t.text == "back" else []
        return 1, [("direction", lx.DIRECTIONS[lem], None), *back]
    if lem in lx.HORIZONTAL:
        return 1, [("direction", "side", None)]
    return _manner(lem, nxt, t)


def _turn_fraction(lem: str, nxt: Token | None) -> Found | None:
    """ "a quarter turn", "half a circle", "a full rotation"."""
    after = nxt.lemma if nxt is not None else ""
    circle: list[Mod] = [("circle", True, None)] if after == "circle" else []
    if lem == lx.QUARTER:
        return (2 if after in lx.QUARTER_OF else 1), [("angle", 90.0, None), *circle]
    if lem in lx.HALF and after in lx.HALF_OF:
        return 2, [("angle", 180.0, None), *circle]
    if lem in lx.WHOLE and after in lx.WHOLE_OF:
        return 2, [("angle", 360.0, None), ("circle", True, None)]
    return None


def _source(toks: list[Token], i: int) -> Found | None:
    """Where a push comes from: "from the left", "in the back", "on the right shoulder"."""
    lem = toks[i].lemma
    if i + 1 >= len(toks):
        return None
    if lem == "from":
        j = i + 1
        while j < len(toks) and toks[j].lemma in DETERMINERS:
            j += 1
        if j < len(toks) and toks[j].lemma in lx.SOURCES:
            return j - i + 1, [("source", lx.SOURCES[toks[j].lemma], None)]
    if lem in ("in", "at", "on"):
        j = i + 1
        while j < len(toks) and toks[j].lemma in DETERMINERS - {"a"}:
            j += 1
        if j > i + 1 and j < len(toks) and toks[j].lemma in lx.HIT_PLACES:
            return j - i + 1, [("source", lx.HIT_PLACES[toks[j].lemma], None)]
        if j + 1 < len(toks) and toks[j].lemma in ("left", "right") and toks[j + 1].lemma in lx.HIT_PARTS:
            return j - i + 2, [("source", toks[j].lemma, None)]
    return None


def _manner(lem: str, nxt: Token | None, t: Token) -> Found | None:
    """Speed, size, limbs, body parts and places, conditions ("tired": slower), climbing."""
    if lem in lx.INTENSIFIERS and nxt is not None and (nxt.lemma in lx.SPEEDS or nxt.lemma in lx.SIZES):
        if nxt.lemma in lx.SPEEDS:
            return 2, [("speed", lx.SPEEDS[nxt.lemma] ** 1.4, None)]
        return 2, [("scale", lx.SIZES[nxt.lemma] ** 1.4, None)]
    if lem in lx.SPEEDS:
        return 1, [("speed", lx.SPEEDS[lem], None)]
    if lem in lx.SIZES:
        return 1, [("scale", lx.SIZES[lem], None)]
    if lem in lx.ARM_WORDS or lem in lx.LEG_WORDS:
        limb: list[Mod] = [("limb", "arm" if lem in lx.ARM_WORDS else "leg", None)]
        if t.plural and lem not in lx.FINGER_WORDS:
            limb.append(("plural", True, _limb(t)))
        return 1, limb
    if lem in lx.BODY_PARTS:
        return 1, [("target", lem, None)]
    if lem in lx.PLACES:
        return 1, [("target", lx.PLACES[lem], None)]
    if lem in lx.WEARY:
        return 1, [("speed", lx.WEARY_SPEED, None)]
    if lem in lx.CLIMBING:
        return 1, [("style", "climb", None)]
    return None


def _size(toks: list[Token], i: int) -> Found | None:
    """ "3 meters wide", "2 m across", "1 meter in diameter", "a radius of 2 meters": a path's size."""
    unit = toks[i + 1].lemma if i + 1 < len(toks) else ""
    value = toks[i].number
    if unit not in lx.DISTANCE_UNITS or value is None:
        return None
    metres = value * lx.DISTANCE_UNITS[unit]
    after = [t.lemma for t in toks[i + 2 : i + 4]]
    before = {t.lemma for t in toks[max(0, i - 3) : i]}
    if after[:1] and after[0] in lx.RADIUS:
        return 3, [("size", 2.0 * metres, None)]
    if after[:1] and after[0] in lx.ACROSS:
        return 3, [("size", metres, None)]
    if after[:2] == ["in", "diameter"]:
        return 4, [("size", metres, None)]
    if before & lx.RADIUS:
        return 2, [("size", 2.0 * metres, None)]
    if before & lx.ACROSS:
        return 2, [("size", metres, None)]
    return None


def _number_modifier(value: float, nxt: Token | None, nxt2: Token | None) -> Found:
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
        return 2, [("count", int(round(value)), None), ("times", value, None)]
    if unit in lx.ROUNDS:
        return 2, [("angle", 360.0 * value, None), ("circle", True, None)]
    if unit == lx.QUARTER:
        return 2, [("angle", 90.0 * value, None)]
    if unit in lx.COUNT_NOUNS or unit in lx.FINGER_WORDS:  # "three jumps", "two fingers"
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


def _side_or_direction(toks: list[Token], i: int) -> Found:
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


def _attach(items: list[Item], mods: list[tuple[int, int, str, Any, str | None]]) -> None:
    live = [it for it in items if not it.negated]
    if not live:
        return
    for pos, width, fld, value, limb in mods:
        target = _choose(live, pos, fld, limb, value)
        target.spans += [k for k in range(pos, pos + width) if k not in target.spans]
        if fld == "either":
            fld = "side" if kind_of(target.kind).side_words else "direction"
        target.mods.append((fld, value))
        if limb and fld == "side":
            target.mods.append(("limb", limb))


def _choose(items: list[Item], pos: int, fld: str, limb: str | None, value: Any = None) -> Item:
    def fits(it: Item) -> bool:
        if limb is not None:
            return limb in kind_of(it.kind).limb_words
        if fld == "direction" and value in PATH_SHAPES:  # "traces a figure eight by walking": the walk's
            return kind_of(it.kind).path == "gait"
        if fld in ("steps", "distance", "in_place", "circle"):
            return it.family in ("travel", "legs") and not it.weak
        if fld == "source":
            return "source" in kind_of(it.kind).takes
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
