"""Description to clauses of recognised phrases: actions, head and finger cues, and their modifiers.

The parser never raises: anything it cannot use is kept as an unparsed phrase.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.text import Token, tokenize

PASSIVE_MARKERS = frozenset({"be", "is", "are", "was", "were", "been", "being", "get", "gets", "got", "getting", "receive"})
PASSIVE_FORMS = frozenset({"pushed", "shoved", "bumped", "knocked", "nudged", "jostled", "perturbed", "disturbed", "struck"})
SIDE_FIRST = frozenset({
    "wave", "punch", "kick", "salute", "throw", "lift_leg", "stomp", "raise", "show_hand", "high_five", "handshake",
    "hands_on", "catch", "lunge", "pick_up", "put_down", "drink", "phone", "wipe", "stir", "swing", "clap", "spread",
    "cross_arms", "reach",
})  # fmt: skip


@dataclass
class Item:
    """One recognised phrase with the modifiers attached to it."""

    kind: str  # body kind, "head:<kind>" or "hand:<gesture>"
    pos: int  # index of its first word in the clause
    words: list[str]
    fixed: dict[str, Any]  # parameters given by the pattern itself
    matched: list[str]  # lemmas of the pattern words
    gerund: bool = False
    negated: bool = False
    mods: list[tuple[str, Any]] = field(default_factory=list)  # (field, value) in text order

    @property
    def family(self) -> str:
        if ":" in self.kind:
            return self.kind.split(":")[0]
        return lx.FAMILY.get(self.kind, "body")

    @property
    def weak(self) -> bool:
        return bool(self.fixed.get("weak"))


@dataclass
class Clause:
    """Words between two connectors, with how the clause relates to the one before it."""

    tokens: list[Token]
    relation: str  # "first" | "seq" | "sim" | "and" | "comma" | "after"
    items: list[Item] = field(default_factory=list)
    unparsed: list[str] = field(default_factory=list)
    repeat: bool = False  # "... and again", "does it again"

    @property
    def text(self) -> str:
        return " ".join(t.text for t in self.tokens)


@dataclass(frozen=True)
class _Pattern:
    elements: tuple[frozenset[str], ...]
    kind: str
    fixed: dict[str, Any]


@lru_cache(maxsize=1)
def _patterns() -> tuple[_Pattern, ...]:
    def element(text: str) -> frozenset[str]:
        words = set(text.split("|"))
        if "@part" in words:
            words = (words - {"@part"}) | set(lx.BODY_PARTS)
        return frozenset(words)

    pats = [_Pattern(tuple(element(e) for e in p.split()), kind, fixed) for p, kind, fixed in lx.PATTERNS]
    return tuple(sorted(pats, key=lambda p: -len(p.elements)))


def parse(text: str) -> list[Clause]:
    """Clauses of ``text`` with their items; an empty list for an empty description."""
    clauses = split(tokenize(text))
    out: list[Clause] = []
    for clause in clauses:
        _match(clause)
        _modifiers(clause)
        if not clause.items and out and out[-1].items and _directions_only(clause):
            # "walks backward and then forward": the verb carries over to a clause of directions
            last = out[-1].items[-1]
            clause.items = [Item(kind=last.kind, pos=0, words=list(last.words), fixed=dict(last.fixed), matched=list(last.matched))]
            clause.__dict__["_used"] = [False] * len(clause.tokens)
            _modifiers(clause)
            out.append(clause)
            continue
        if not clause.items and out and clause.relation in ("and", "comma") and not clause.repeat and _has_content(clause):
            merged = Clause(out[-1].tokens + clause.tokens, out[-1].relation)
            _match(merged)
            _modifiers(merged)
            if len(merged.items) >= len(out[-1].items):
                out[-1] = merged
                continue
        out.append(clause)
    return out


def _directions_only(clause: Clause) -> bool:
    words = [t.lemma for t in clause.tokens if not t.is_punct and t.lemma not in lx.STOPWORDS - {"around"}]
    return bool(words) and all(w in lx.DIRECTIONS or w in lx.SPEEDS or w in ("again",) for w in words)


def _has_content(clause: Clause) -> bool:
    return any(not t.is_punct and t.lemma not in lx.STOPWORDS for t in clause.tokens)


# --- clauses -----------------------------------------------------------------------------------------


def split(tokens: list[Token]) -> list[Clause]:
    """Cut the token stream at sentence ends, commas and connectors."""
    clauses: list[Clause] = []
    current: list[Token] = []
    relation = "first"
    sim_next = False  # "While walking, he waves": the clause after the comma runs at the same time

    def close(next_relation: str) -> None:
        nonlocal current, relation, sim_next
        if any(not t.is_punct for t in current):
            clauses.append(Clause(current, relation))
            relation = next_relation
            if sim_next and next_relation == "comma":
                relation, sim_next = "sim", False
        else:
            relation = _stronger(relation, next_relation) if clauses else relation
        current = []

    n = len(tokens)
    for i, tok in enumerate(tokens):
        lem = tok.lemma
        nxt = tokens[i + 1].lemma if i + 1 < n else ""
        opening = not any(not t.is_punct for t in current)
        if tok.text in (".", ";", "!", "?", ":"):
            close("seq")
            sim_next = False
        elif tok.text == ",":
            close("comma")
        elif lem == "then" or (lem in lx.SEQUENCE_WORDS and not (lem == "next" and nxt == "to")):
            close("seq")
        elif lem == "after":
            if not (opening and relation in ("first", "seq")):
                close("after")
        elif lem in lx.SIMULTANEOUS_WORDS:
            if _rest_is_empty(tokens, i + 1):
                relation = "sim" if clauses else relation
            elif opening and relation in ("first", "seq"):
                sim_next = True
            else:
                close("sim")
        elif lem == "and":
            close("and")
        else:
            current.append(tok)
    close("seq")
    for clause in clauses:
        if any(t.lemma in ("again", "repeat", "repeatedly") for t in clause.tokens):
            clause.repeat = True
    return clauses


def _stronger(a: str, b: str) -> str:
    order = ["first", "comma", "and", "seq", "after", "sim"]
    return a if order.index(a) >= order.index(b) else b


def _rest_is_empty(tokens: list[Token], start: int) -> bool:
    for tok in tokens[start:]:
        if tok.is_punct or tok.lemma in ("and", "then"):
            return True
        if tok.lemma not in lx.STOPWORDS:
            return False
    return True


# --- phrase matching ------------------------------------------------------------------------------------


def _match(clause: Clause) -> None:
    toks = clause.tokens
    lemmas = [t.lemma for t in toks]
    used = [False] * len(toks)
    items: list[Item] = []
    for pat in _patterns():
        start = 0
        while start < len(toks):
            found = _find(pat, lemmas, used, start)
            if found is None:
                break
            idx = found
            kind = pat.kind
            if kind in ("pushed", "push") or (kind == "punch" and lemmas[idx[0]] in ("hit", "strike")):
                passive = _passive(toks, idx[0])
                if pat.fixed.get("passive") and not passive:
                    start = idx[0] + 1
                    continue
                if not pat.fixed.get("passive") and passive:
                    start = idx[0] + 1
                    continue
            if kind == "hands_on" and any(lemmas[k] in ("above", "up", "high", "overhead", "toward", "towards") for k in range(idx[0], idx[-1])):
                start = idx[0] + 1  # "puts a hand up above the head" raises it, touches nothing
                continue
            for k in idx:
                used[k] = True
            neg = any(toks[j].lemma in lx.NEGATIONS for j in range(max(0, idx[0] - 2), idx[0]))
            items.append(
                Item(
                    kind=kind,
                    pos=idx[0],
                    words=[toks[k].text for k in idx],
                    fixed=dict(pat.fixed),
                    matched=[lemmas[k] for k in idx],
                    gerund=toks[idx[0]].text.endswith("ing"),
                    negated=neg,
                )
            )
            start = idx[-1] + 1
    items = sorted(items, key=lambda it: it.pos)
    items = _step_nouns(items, toks, used)
    clause.items = _merge_travel(items)
    clause.__dict__["_used"] = used


TRAVEL_KINDS = ("walk", "jog", "run")


def _step_nouns(items: list[Item], toks: list[Token], used: list[bool]) -> list[Item]:
    """"walks 4 steps", "a turn in 4 steps": beside another travel phrase the noun "steps" counts steps."""
    travel = [it for it in items if it.family == "travel"]
    out = []
    for it in items:
        noun = it.fixed.get("stepping") and len(it.words) == 1 and it.pos > 0
        if noun and len(travel) > 1 and it.matched[0] in lx.STEP_NOUNS:
            used[it.pos] = False
            travel.remove(it)
            continue
        out.append(it)
    return out


def _merge_travel(items: list[Item]) -> list[Item]:
    """Travel phrases side by side in one clause describe one path: "walks a right turn", "walks straight back"."""
    out: list[Item] = []
    for it in items:
        prev = out[-1] if out else None
        if prev is not None and prev.kind in TRAVEL_KINDS and not prev.negated and not it.negated:
            if it.kind == "turn" and not it.fixed.get("style"):
                prev.fixed.setdefault("curve_from_turn", True)
                prev.words += it.words
                continue
            if it.kind in TRAVEL_KINDS:
                for key, value in it.fixed.items():
                    prev.fixed.setdefault(key, value) if key != "direction" else prev.fixed.__setitem__(key, value)
                if it.kind != "walk":
                    prev.kind = it.kind
                prev.words += it.words
                continue
        out.append(it)
    return out


def _find(pat: _Pattern, lemmas: list[str], used: list[bool], start: int) -> list[int] | None:
    for i in range(start, len(lemmas)):
        if used[i] or lemmas[i] not in pat.elements[0]:
            continue
        idx = [i]
        ok = True
        for element in pat.elements[1:]:
            j0 = idx[-1] + 1
            hit = next((j for j in range(j0, min(len(lemmas), j0 + lx.GAP + 1)) if not used[j] and lemmas[j] in element), None)
            if hit is None:
                ok = False
                break
            idx.append(hit)
        if ok:
            return idx
    return None


def _passive(toks: list[Token], i: int) -> bool:
    if toks[i].text in PASSIVE_FORMS:
        return True
    before = {t.text for t in toks[max(0, i - 3) : i]} | {t.lemma for t in toks[max(0, i - 3) : i]}
    if before & PASSIVE_MARKERS:
        return True
    return i > 1 and toks[i - 1].text in ("a", "the") and toks[i - 2].lemma in ("receive", "get", "take", "feel")


# --- modifiers ----------------------------------------------------------------------------------------------


def _modifiers(clause: Clause) -> None:
    toks = clause.tokens
    used: list[bool] = clause.__dict__.get("_used", [False] * len(toks))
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
        return (2 if nxt is not None and nxt.lemma in ("circle", "turn", "rotation") else 1), [("angle", 90.0, None)] + circle
    if lem in ("half", "semicircle") and nxt is not None and nxt.lemma in ("circle", "turn", "rotation", "way", "spin"):
        circle = [("circle", True, None)] if nxt.lemma == "circle" else []
        return 2, [("angle", 180.0, None)] + circle
    if lem in ("full", "complete", "whole", "entire") and nxt is not None and nxt.lemma in ("circle", "turn", "rotation", "spin", "revolution", "round"):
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
            src = {"front": "forward", "back": "backward", "behind": "backward", "rear": "backward"}.get(toks[j].lemma, toks[j].lemma)
            return j - i + 1, [("source", src, None)]
    if lem in ("in", "at", "on") and nxt is not None:
        j = i + 1
        while j < len(toks) and toks[j].lemma in ("the", "his", "her", "its", "their"):
            j += 1
        if j > i + 1 and j < len(toks) and toks[j].lemma in ("back", "front", "chest", "rear"):
            src = "backward" if toks[j].lemma in ("back", "rear") else "forward"
            return j - i + 1, [("source", src, None)]
        if j + 1 < len(toks) and toks[j].lemma in ("left", "right") and toks[j + 1].lemma in ("shoulder", "side", "arm", "hip"):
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
        return 1, [("limb", "arm" if lem in lx.ARM_WORDS else "leg", None)] + ([("plural", True, _limb(t))] if t.plural else [])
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
            if limb and all(toks[j].lemma in ("hand", "arm", "leg", "foot", "and", "the", "his", "her") for j in range(i + 1, i + k)):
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
        content = not u and not tok.is_punct and tok.number is None and tok.lemma not in lx.STOPWORDS and tok.lemma not in lx.FILLER
        if content:
            run.append(tok.text)
        elif run and (u or tok.is_punct or tok.lemma not in lx.STOPWORDS):
            phrases.append(" ".join(run))
            run = []
    if run:
        phrases.append(" ".join(run))
    return phrases
