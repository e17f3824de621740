"""The composer's vocabulary in one place: the records' phrases (``kinds/``), the modifier words
(``words.py``), connectors and stop words (``grammar.py``), spelling (``spelling.py``).

Consecutive words of a phrase may be up to ``GAP`` words apart ("shakes his head" matches "shake head").
"""

from __future__ import annotations

from functools import lru_cache

from harmon.motion.generators.composer.grammar import (
    FILLER,
    NEGATIONS,
    SEQUENCE_WORDS,
    SIMULTANEOUS_WORDS,
    STOPWORDS,
)
from harmon.motion.generators.composer.kinds import KINDS
from harmon.motion.generators.composer.spelling import COUNT_WORDS, IRREGULAR, NUMBER_WORDS, PHRASES, TYPOS  # noqa: F401
from harmon.motion.generators.composer.words import (  # noqa: F401
    ACROSS,
    ALTERNATING,
    ARM_WORDS,
    BODY_PARTS,
    CLIMBING,
    COUNT_NOUNS,
    DIRECTIONS,
    DISTANCE_UNITS,
    FINGER_WORDS,
    HALF,
    HALF_OF,
    HIT_PARTS,
    HIT_PLACES,
    HORIZONTAL,
    IN_PLACE,
    INTENSIFIERS,
    LEG_WORDS,
    NOUNS,
    PLACES,
    QUARTER,
    QUARTER_OF,
    RADIUS,
    ROUNDS,
    SECONDS,
    SIDE_WORDS,
    SIDES,
    SIZES,
    SOURCES,
    SPEEDS,
    STEP_NOUNS,
    TARGET_ALIASES,
    WEARY,
    WEARY_SPEED,
    WHOLE,
    WHOLE_OF,
)

GAP = 4  # words allowed between consecutive phrase words
EXTRA_WORDS = frozenset(
    "quarter half full complete whole entire degree hello goodbye again repeat table window wall desk floor "
    "ground ball spot place in on".split()
)  # words with a meaning outside the phrases and modifier tables


def pattern_words() -> set[str]:
    words: set[str] = set(BODY_PARTS)
    for kind in KINDS.values():
        for phrase in kind.phrases:
            for element in phrase.words.split():
                words.update(w for w in element.split("|") if not w.startswith("@"))
    return words


@lru_cache(maxsize=1)
def vocabulary() -> frozenset[str]:
    """Every lemma the parser gives meaning to."""
    words = pattern_words()
    words |= set(DIRECTIONS) | set(SPEEDS) | set(SIZES) | set(SIDES) | set(COUNT_WORDS) | set(NUMBER_WORDS)
    words |= ARM_WORDS | LEG_WORDS | BODY_PARTS | NOUNS | COUNT_NOUNS | STEP_NOUNS | set(DISTANCE_UNITS)
    words |= SECONDS | INTENSIFIERS | SEQUENCE_WORDS | SIMULTANEOUS_WORDS | NEGATIONS | FILLER | STOPWORDS
    words |= set(PLACES) | RADIUS | ACROSS
    return frozenset(words | EXTRA_WORDS)


@lru_cache(maxsize=1)
def counted() -> frozenset[str]:
    """Lemmas a number word comes before: "three times", "two steps", "five meters", "two circles"."""
    return frozenset({"time", "degree"} | COUNT_NOUNS | STEP_NOUNS | set(DISTANCE_UNITS) | SECONDS | ROUNDS)


@lru_cache(maxsize=1)
def surface_forms() -> dict[str, str]:
    """Inflected forms of the content vocabulary -> lemma, for repairing misspellings."""
    out: dict[str, str] = {}
    content = pattern_words() | set(DIRECTIONS) | set(SPEEDS) | set(SIZES) | BODY_PARTS | ARM_WORDS | LEG_WORDS
    for lemma in sorted(content):
        if len(lemma) < 4 or "_" in lemma:
            continue
        stem = lemma[:-1] if lemma.endswith("e") else lemma
        for form in (lemma, lemma + "s", lemma + "es", stem + "ing", stem + "ed"):
            out.setdefault(form, lemma)
    return out
