"""Recognising action phrases in a clause: the records' phrases with gaps, passive voice, negation."""

from __future__ import annotations

from collections.abc import Iterator

from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.clauses import Clause, Item
from harmon.motion.generators.composer.grammar import ARTICLES, NEGATIONS, PASSIVE_FORMS, PASSIVE_MARKERS, RECEIVING
from harmon.motion.generators.composer.kinds import Kind, Phrase, kind_of, phrases_for
from harmon.motion.generators.composer.text import Token


def match(clause: Clause) -> None:
    """Find the action, head and finger phrases of a clause.

    Longer phrases are matched first. Among phrases of one length, a strong phrase before a weak one
    ("lifts up the feet": "lift foot", not "lift up"), then the match whose words lie closest together
    ("holds something in the right hand": "hold something", not "hold ... hand"); no two phrases of
    one length name the same words, so the order of the records does not matter.
    """
    toks = clause.tokens
    lemmas = [t.lemma for t in toks]
    used = [False] * len(toks)
    items: list[Item] = []
    for group in _by_length(phrases_for(set(lemmas))):
        while True:
            best: tuple[bool, int, int, int, Kind, Phrase, list[int]] | None = None
            for order, (kind, phrase) in enumerate(group):
                for idx in _matches(phrase.elements, lemmas, used):
                    if not _fits(kind, phrase, toks, lemmas, idx):
                        continue
                    key = (bool(phrase.fixed.get("weak")), idx[-1] - idx[0], idx[0], order)
                    if best is None or key < best[:4]:
                        best = (*key, kind, phrase, idx)
            if best is None:
                break
            *_, kind, phrase, idx = best
            item = _item(kind, phrase, toks, lemmas, idx)
            for k in item.spans:  # its words and a negation before them ("without moving")
                used[k] = True
            items.append(item)
    items = sorted(items, key=lambda it: it.pos)
    items = _step_nouns(items, toks, used)
    clause.items = _merge_travel(items)
    clause.used = used


def _by_length(pairs: list[tuple[Kind, Phrase]]) -> list[list[tuple[Kind, Phrase]]]:
    groups: dict[int, list[tuple[Kind, Phrase]]] = {}
    for kind, phrase in pairs:
        groups.setdefault(len(phrase.elements), []).append((kind, phrase))
    return [groups[n] for n in sorted(groups, reverse=True)]


def _fits(kind: Kind, phrase: Phrase, toks: list[Token], lemmas: list[str], idx: list[int]) -> bool:
    if phrase.voice is not None and (phrase.voice == "passive") != _passive(toks, idx[0]):
        return False
    return kind.accept is None or kind.accept(lemmas, idx)


def _item(kind: Kind, phrase: Phrase, toks: list[Token], lemmas: list[str], idx: list[int]) -> Item:
    negation = [j for j in range(max(0, idx[0] - 2), idx[0]) if toks[j].lemma in NEGATIONS]
    return Item(
        kind=kind.name,
        family=kind.family,
        pos=idx[0],
        words=[toks[k].text for k in idx],
        fixed=dict(phrase.fixed),
        matched=[lemmas[k] for k in idx],
        gerund=toks[idx[0]].text.endswith("ing"),
        negated=bool(negation),
        spans=negation + list(idx),
    )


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
    """Phrases of one path side by side describe one path: "walks a right turn", "walks straight back"."""
    out: list[Item] = []
    for it in items:
        prev = out[-1] if out else None
        if prev is not None and kind_of(prev.kind).path == "gait" and not prev.negated and not it.negated:
            path = kind_of(it.kind).path
            if path == "turn" and not it.fixed.get("style"):
                prev.fixed.setdefault("curve_from_turn", True)
                prev.words += it.words
                continue
            if path == "gait":
                for key, value in it.fixed.items():
                    if key == "direction":
                        prev.fixed[key] = value
                    else:
                        prev.fixed.setdefault(key, value)
                if not kind_of(it.kind).plain_gait:
                    prev.kind = it.kind  # "walks ... jogging": the jog
                prev.words += it.words
                continue
        out.append(it)
    return out


_BODY = lx.ARM_WORDS | lx.LEG_WORDS | lx.BODY_PARTS


def _matches(elements: tuple[frozenset[str], ...], lemmas: list[str], used: list[bool]) -> Iterator[list[int]]:
    """Every match of a phrase on unused words: for each word that can start it, the next words are
    the first fitting ones within ``GAP`` words."""
    for i in range(len(lemmas)):
        if used[i] or lemmas[i] not in elements[0]:
            continue
        idx = [i]
        for element in elements[1:]:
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
                break
            idx.append(hit)
        else:
            yield idx


def _passive(toks: list[Token], i: int) -> bool:
    if toks[i].text in PASSIVE_FORMS:
        return True
    before = {t.text for t in toks[max(0, i - 3) : i]} | {t.lemma for t in toks[max(0, i - 3) : i]}
    if before & PASSIVE_MARKERS:
        return True
    return i > 1 and toks[i - 1].text in ARTICLES and toks[i - 2].lemma in RECEIVING
