"""Clauses of a description and the phrases recognised in them; cutting text at connectors."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from harmon.motion.generators.composer.grammar import AGAIN_WORDS, SEQUENCE_WORDS, SIMULTANEOUS_WORDS, STOPWORDS
from harmon.motion.generators.composer.text import Token


@dataclass
class Item:
    """One recognised phrase with the modifiers attached to it."""

    kind: str  # the record's name: a body kind, "head:<kind>" or "hand:<gesture>"
    family: str  # the record's family: travel, legs, body, arms, head, hand
    pos: int  # index of its first word in the clause
    words: list[str]
    fixed: dict[str, Any]  # parameters given by the pattern itself
    matched: list[str]  # lemmas of the pattern words
    gerund: bool = False
    negated: bool = False
    mods: list[tuple[str, Any]] = field(default_factory=list)  # (field, value) in text order
    spans: list[int] = field(default_factory=list)  # positions in the clause of its words and its modifiers' words
    ref: int = -1  # its number among the phrases of the text (``MotionPlan.reading``), once interpreted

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
    used: list[bool] = field(default_factory=list)  # per token: taken by a phrase or a modifier

    @property
    def text(self) -> str:
        return " ".join(t.text for t in self.tokens)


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
        elif lem == "then" or (lem in SEQUENCE_WORDS and not (lem == "next" and nxt == "to")):
            close("seq")
        elif lem == "after":
            if not (opening and relation in ("first", "seq")):
                close("after")
        elif lem in SIMULTANEOUS_WORDS:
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
        if any(t.lemma in AGAIN_WORDS for t in clause.tokens):
            clause.repeat = True
    return clauses


def _stronger(a: str, b: str) -> str:
    order = ["first", "comma", "and", "seq", "after", "sim"]
    return a if order.index(a) >= order.index(b) else b


def _rest_is_empty(tokens: list[Token], start: int) -> bool:
    for tok in tokens[start:]:
        if tok.is_punct or tok.lemma in ("and", "then"):
            return True
        if tok.lemma not in STOPWORDS:
            return False
    return True
