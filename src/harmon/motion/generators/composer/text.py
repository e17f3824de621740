"""Text to tokens: normalisation, spelling repair, number words, and lemmas (walked, walking -> walk)."""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from functools import lru_cache

from harmon.motion.generators.composer import lexicon

_NUMBER = re.compile(r"\d+(?:\.\d+)?")
_TOKEN = re.compile(r"\d+(?:\.\d+)?|[a-z]+(?:_[a-z]+)*|[.,;:!?]")
PUNCTUATION = frozenset(".,;:!?")


@dataclass(frozen=True)
class Token:
    """One word of a description."""

    text: str  # the word as written (lower case, spelling repaired)
    lemma: str  # dictionary form used for matching
    index: int  # position in the description
    number: float | None = None  # value of a number word or numeral
    plural: bool = False  # a plural noun ("hands", "feet")

    @property
    def is_punct(self) -> bool:
        return self.text in PUNCTUATION


def normalise(text: str) -> str:
    """Lower case, ASCII punctuation, joined multi-word phrases (see ``lexicon.PHRASES``)."""
    s = str(text).lower()
    s = s.replace("\u2019", "'").replace("\u2018", "'").replace("`", "'").replace("\u00b0", " degrees ")
    s = re.sub(r"(\d),(\d)", r"\1.\2", s)
    s = re.sub(r"(\d)\s*(?:deg|degrees?)\b", r"\1 degrees", s)
    s = re.sub(r"(\d)\s*(m|cm|s|sec|ft)\b", r"\1 \2", s)
    s = re.sub(r"(\d)(st|nd|rd|th)\b", r"\1", s)
    s = re.sub(r"[-/]", " ", s)
    s = re.sub(r"'s\b", "", s)
    s = re.sub(r"n't\b", " not", s)
    s = s.replace("'", "")
    s = re.sub(r"[^a-z0-9.,;:!? ]+", " ", s)
    s = re.sub(r"(?<!\d)\.(?!\d)", " . ", s)
    s = re.sub(r"([,;:!?])", r" \1 ", s)
    words = s.split()
    words = [lexicon.TYPOS.get(w, w) for w in words]
    s = " " + " ".join(words) + " "
    for phrase, joined in lexicon.PHRASES:
        s = s.replace(f" {phrase} ", f" {joined} ")
    return s.strip()


def tokenize(text: str) -> list[Token]:
    """Tokens of ``text`` with lemmas and number values; never raises."""
    words = _TOKEN.findall(normalise(text))
    words = _join_numbers(words)
    tokens = []
    for i, w in enumerate(words):
        number = _number_value(w)
        lemma = w if number is not None or w in PUNCTUATION else lemmatize(w)
        plural = lemma in lexicon.NOUNS and w != lemma and (w.endswith("s") or w in ("feet",))
        tokens.append(Token(text=w, lemma=lemma, index=i, number=number, plural=plural))
    return tokens


def _number_value(word: str) -> float | None:
    if _NUMBER.fullmatch(word):
        return float(word)
    return None


def _join_numbers(words: list[str]) -> list[str]:
    """Number words to numerals: "forty five" -> "45", "three and a half" -> "3.5", "twice" stays;
    a misspelt number word before what it counts is read ("thre times" -> "3 times")."""
    words = [_repaired_number(words, i) or w for i, w in enumerate(words)]
    out: list[str] = []
    i = 0
    while i < len(words):
        if words[i] in lexicon.NUMBER_WORDS or (_NUMBER.fullmatch(words[i]) and _more_number(words, i + 1)):
            value, j = _read_number(words, i)
            out.append(_fmt(value))
            i = j
            continue
        out.append(words[i])
        i += 1
    return out


def _repaired_number(words: list[str], i: int) -> str | None:
    """The number word a misspelt word before a counted or measured word stands for ("fiev steps")."""
    w = words[i]
    if len(w) < 3 or w in lexicon.NUMBER_WORDS or w in lexicon.vocabulary() or i + 1 >= len(words):
        return None
    if lemmatize(words[i + 1]) not in lexicon.counted():
        return None
    close = difflib.get_close_matches(w, list(lexicon.NUMBER_WORDS), n=1, cutoff=0.66)
    return close[0] if close else None


def _more_number(words: list[str], i: int) -> bool:
    return i + 2 < len(words) and words[i] == "and" and words[i + 1] == "a" and words[i + 2] == "half"


def _read_number(words: list[str], i: int) -> tuple[float, int]:
    total, current = 0.0, 0.0
    j = i
    while j < len(words):
        w = words[j]
        if w in lexicon.NUMBER_WORDS:
            v = lexicon.NUMBER_WORDS[w]
            if v == 100:
                current = max(current, 1.0) * 100
            else:
                current += v
            j += 1
        elif _NUMBER.fullmatch(w) and j == i:
            current += float(w)
            j += 1
        elif w == "and" and j + 1 < len(words) and words[j + 1] in lexicon.NUMBER_WORDS and current >= 100:
            j += 1
        else:
            break
    if _more_number(words, j):
        current += 0.5
        j += 3
    return total + current, j


def _fmt(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else f"{value:g}"


@lru_cache(maxsize=8192)
def lemmatize(word: str) -> str:
    """Dictionary form of ``word``, preferring forms the lexicon knows; fixes near-miss spellings."""
    if word in lexicon.IRREGULAR:
        return lexicon.IRREGULAR[word]
    known = lexicon.vocabulary()
    if word in known:
        return word
    for cand in _candidates(word):
        if cand in known:
            return cand
    if len(word) >= 5 and word not in lexicon.STOPWORDS:
        forms = lexicon.surface_forms()
        close = difflib.get_close_matches(word, list(forms), n=1, cutoff=0.86)
        if close:
            return forms[close[0]]
    return word


def _candidates(w: str) -> list[str]:
    out = []
    if w.endswith("ies") and len(w) > 4:
        out.append(w[:-3] + "y")
    if w.endswith("s") and len(w) > 3:
        out.append(w[:-1])  # "toes" -> "toe", "bites" -> "bite" before "touches" -> "touch"
    if w.endswith("es") and len(w) > 3:
        out.append(w[:-2])
    for suffix in ("ing", "ed", "er"):
        if w.endswith(suffix) and len(w) > len(suffix) + 2:
            stem = w[: -len(suffix)]
            out += [stem, stem + "e"]
            if len(stem) > 2 and stem[-1] == stem[-2]:
                out.append(stem[:-1])
            if stem.endswith("i"):
                out.append(stem[:-1] + "y")
    if w.endswith("ly") and len(w) > 4:
        out.append(w[:-2])
    return out
