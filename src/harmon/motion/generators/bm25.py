"""Text retrieval for motion libraries: light term normalisation and Okapi BM25 ranking.

Terms are lower-case words with stop words removed, plural / -ing / -ed / -ly endings stripped,
and a small table of motion synonyms folded onto one term (``goodbye`` -> wave, ``arm`` -> hand).
"""

from __future__ import annotations

import math
import re
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

STOP_WORDS = frozenset(
    "a an the with his her their its your my our this that these those person someone somebody man"
    " woman boy girl guy people human robot he she they it is are was were be being been and or then"
    " to of in on at by for from as while into onto so very some there here slowly quickly".split()
)

# stemmed word -> stemmed term it stands for
SYNONYMS: dict[str, str] = {
    **dict.fromkeys(("hello", "hi", "greet", "goodby", "bye", "byeby", "farewel"), "wav"),
    **dict.fromkeys(("arm",), "hand"),
    **dict.fromkeys(("lift", "rais", "rise", "hold"), "rais"),
    **dict.fromkeys(("stroll", "strid", "march", "step"), "walk"),
    **dict.fromkeys(("jog",), "run"),
    **dict.fromkeys(("sprint", "dash", "rush"), "dash"),
    **dict.fromkeys(("backward", "back", "revers"), "back"),
    **dict.fromkeys(("hit", "strik", "jab", "box"), "punch"),
    **dict.fromkeys(("slash", "cut", "sword", "chop"), "slash"),
    **dict.fromkeys(("beckon", "summon"), "call"),
    **dict.fromkeys(("guid", "lead", "usher", "direct", "show"), "guid"),
    **dict.fromkeys(("respond", "reply", "answer", "acknowledg"), "respond"),
    **dict.fromkeys(("spin", "rotat"), "turn"),
    **dict.fromkeys(("bow", "curtsy"), "bow"),
}

_WORD = re.compile(r"[a-z]+")


def stem(word: str) -> str:
    """A light English stem: ``waving``/``waves``/``waved`` -> ``wav``, ``hands`` -> ``hand``."""
    w = word
    if len(w) > 4 and w.endswith("ies"):
        w = w[:-3] + "y"
    elif len(w) > 4 and w.endswith(("ches", "shes", "sses", "xes", "zes")):
        w = w[:-2]
    elif len(w) > 3 and w.endswith("s") and not w.endswith(("ss", "us")):
        w = w[:-1]
    for suffix, shortest in (("ing", 6), ("ed", 5)):
        if len(w) >= shortest and w.endswith(suffix):
            w = w[: -len(suffix)]
            if len(w) > 2 and w[-1] == w[-2] and w[-1] not in "lsz":
                w = w[:-1]  # running -> run, stepped -> step
            break
    if len(w) > 4 and w.endswith("ly"):
        w = w[:-2]
    if len(w) > 3 and w.endswith("e"):
        w = w[:-1]
    return w


def analyse(text: str) -> list[tuple[str, str]]:
    """(word, term) pairs of ``text`` in order, stop words dropped."""
    pairs = []
    for word in _WORD.findall(text.lower().replace("-", " ").replace("_", " ")):
        if word in STOP_WORDS:
            continue
        term = stem(word)
        pairs.append((word, SYNONYMS.get(term, term)))
    return pairs


def terms(text: str) -> list[str]:
    return [term for _, term in analyse(text)]


@dataclass(frozen=True)
class Bm25Index:
    """Okapi BM25 over documents given as term lists (``k1``, ``b`` the usual constants)."""

    documents: tuple[tuple[str, ...], ...]
    k1: float = 1.2
    b: float = 0.75

    @classmethod
    def from_texts(cls, texts: Sequence[str]) -> Bm25Index:
        return cls(tuple(tuple(terms(t)) for t in texts))

    @property
    def vocabulary(self) -> set[str]:
        return {t for doc in self.documents for t in doc}

    def idf(self, term: str) -> float:
        n = len(self.documents)
        df = sum(1 for doc in self.documents if term in doc)
        return math.log(1.0 + (n - df + 0.5) / (df + 0.5))

    def scores(self, query_terms: Sequence[str]) -> list[float]:
        """One score per document; 0 for a document sharing no term with the query."""
        if not self.documents:
            return []
        average = sum(len(d) for d in self.documents) / len(self.documents) or 1.0
        unique = list(dict.fromkeys(query_terms))
        idf = {t: self.idf(t) for t in unique}
        out = []
        for doc in self.documents:
            counts = Counter(doc)
            norm = self.k1 * (1.0 - self.b + self.b * len(doc) / average)
            out.append(sum(idf[t] * counts[t] * (self.k1 + 1) / (counts[t] + norm) for t in unique if counts[t]))
        return out
