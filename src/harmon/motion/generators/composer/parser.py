"""Description to clauses of recognised phrases: actions, head and finger cues, and their modifiers.

The parser never raises: anything it cannot use is kept as an unparsed phrase.
"""

from __future__ import annotations

from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.clauses import Clause, Item, split
from harmon.motion.generators.composer.modifiers import attach_modifiers
from harmon.motion.generators.composer.phrases import match
from harmon.motion.generators.composer.text import tokenize

__all__ = ["Clause", "Item", "parse"]

MODIFIER_NOUNS = frozenset({"again", "time"})  # "... and then again", "three times": no verb of their own


def parse(text: str) -> list[Clause]:
    """Clauses of ``text`` with their items; an empty list for an empty description."""
    clauses = split(tokenize(text))
    out: list[Clause] = []
    for clause in clauses:
        match(clause)
        attach_modifiers(clause)
        limbs = any(t.lemma in lx.ARM_WORDS or t.lemma in lx.LEG_WORDS for t in clause.tokens)
        carry = not clause.items and out and out[-1].items and _modifiers_only(clause)
        mergeable = limbs or not carry or clause.relation == "comma"  # "walks in a circle, clockwise"
        if (
            not clause.items
            and out
            and clause.relation in ("and", "comma")
            and mergeable
            and not clause.repeat
            and _has_content(clause)
        ):
            merged = Clause(out[-1].tokens + clause.tokens, out[-1].relation)
            match(merged)
            attach_modifiers(merged)
            if len(merged.items) >= len(out[-1].items):
                out[-1] = merged
                continue
        if carry:
            # "walks backward and then forward": the verb carries over to a clause of directions
            last = out[-1].items[-1]
            clause.items = [
                Item(
                    kind=last.kind,
                    family=last.family,
                    pos=0,
                    words=list(last.words),
                    fixed=dict(last.fixed),
                    matched=list(last.matched),
                )
            ]
            clause.used = [False] * len(clause.tokens)
            attach_modifiers(clause)
            out.append(clause)
            continue
        out.append(clause)
    return out


def _modifiers_only(clause: Clause) -> bool:
    """A clause of modifiers alone: "... and then forward", "..., then with the right leg"."""
    words = [t for t in clause.tokens if not t.is_punct and t.lemma not in lx.STOPWORDS - {"around", "both"}]
    known = (
        set(lx.DIRECTIONS)
        | set(lx.SPEEDS)
        | set(lx.SIDES)
        | lx.ARM_WORDS
        | lx.LEG_WORDS
        | set(lx.COUNT_WORDS)
        | MODIFIER_NOUNS
    )
    return bool(words) and all(t.lemma in known or t.number is not None for t in words)


def _has_content(clause: Clause) -> bool:
    return any(not t.is_punct and t.lemma not in lx.STOPWORDS for t in clause.tokens)
