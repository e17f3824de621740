"""Recognising action phrases in a clause: lexicon patterns with gaps, passive voice, negation."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.clauses import Clause, Item
from harmon.motion.generators.composer.text import Token

PASSIVE_MARKERS = frozenset(
    {"be", "is", "are", "was", "were", "been", "being", "get", "gets", "got", "getting", "receive"}
)
PASSIVE_FORMS = frozenset(
    {"pushed", "shoved", "bumped", "knocked", "nudged", "jostled", "perturbed", "disturbed", "struck"}
)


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


def match(clause: Clause) -> None:
    """Find the action, head and finger phrases of a clause (longest patterns first)."""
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
            if kind == "hands_on" and any(
                lemmas[k] in ("above", "up", "high", "overhead", "toward", "towards") for k in range(idx[0], idx[-1])
            ):
                start = idx[0] + 1  # "puts a hand up above the head" raises it, touches nothing
                continue
            if (
                kind == "hands_on"
                and "over" in lemmas[idx[0] : idx[-1]]
                and any(w in ("raise", "lift") for w in lemmas[max(0, idx[0] - 3) : idx[0]])
            ):
                start = idx[0] + 1  # "raises both hands over the head" raises them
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
    clause.used = used


TRAVEL_KINDS = ("walk", "jog", "run")


def _step_nouns(items: list[Item], toks: list[Token], used: list[bool]) -> list[Item]:
    """ "walks 4 steps", "a turn in 4 steps": beside another travel phrase the noun "steps" counts steps."""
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


_BODY = lx.ARM_WORDS | lx.LEG_WORDS | lx.BODY_PARTS


def _find(pat: _Pattern, lemmas: list[str], used: list[bool], start: int) -> list[int] | None:
    for i in range(start, len(lemmas)):
        if used[i] or lemmas[i] not in pat.elements[0]:
            continue
        idx = [i]
        ok = True
        for element in pat.elements[1:]:
            j0 = idx[-1] + 1
            window = range(j0, min(len(lemmas), j0 + lx.GAP + 1))
            if element & _BODY:
                # a body part is the first one named after the previous word: "lifts both hands above
                # the head" lifts the hands, not the head
                hit = next((j for j in window if lemmas[j] in _BODY), None)
                hit = hit if hit is not None and not used[hit] and lemmas[hit] in element else None
            else:
                hit = next((j for j in window if not used[j] and lemmas[j] in element), None)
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
