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


def parse(text: str) -> list[Clause]:
    """Clauses of ``text`` with their items; an empty list for an empty description."""
    clauses = split(tokenize(text))
    out: list[Clause] = []
    for clause in clauses:
        match(clause)
        attach_modifiers(clause)
        if not clause.items and out and out[-1].items and _directions_only(clause):
            # "walks backward and then forward": the verb carries over to a clause of directions
            last = out[-1].items[-1]
            clause.items = [Item(kind=last.kind, pos=0, words=list(last.words), fixed=dict(last.fixed), matched=list(last.matched))]
            clause.used = [False] * len(clause.tokens)
            attach_modifiers(clause)
            out.append(clause)
            continue
        if not clause.items and out and clause.relation in ("and", "comma") and not clause.repeat and _has_content(clause):
            merged = Clause(out[-1].tokens + clause.tokens, out[-1].relation)
            match(merged)
            attach_modifiers(merged)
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
