"""Reading a motion description the way the offline agents need: clauses, timing, sides, counts.

A description is cut into sequential segments at "then", "after that", "afterwards", "finally",
"followed by", "next"; each segment is cut into clauses at commas, "and", "while", "as". A clause
in segment k of n happens during the k-th n-th of the motion, unless it names its own timing
("at the end", "in the first half", "during part 2 of 3", ...).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

_SEQUENTIAL = re.compile(
    r"\s*(?:,\s*)?\b(?:and then|then|after that|afterwards|afterward|finally|followed by|next|"
    r"before finally|and finally|after which|later)\b\s*,?\s*"
)
_SIMULTANEOUS = re.compile(
    r"\s*(?:,|;|\band\b|\bwhile\b|\bas\b|\bwhilst\b|\bwith\b(?=\s+(?:his|her|the|a|its|their)\s+head))\s*"
)
NUMBERS: dict[str, int] = {
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "once": 1,
    "twice": 2,
    "thrice": 3,
    "a couple of": 2,
    "several": 3,
    "a few": 3,
    "repeatedly": 3,
    "multiple": 3,
}
_COUNT = re.compile(
    r"\b(once|twice|thrice|repeatedly|(\d+|one|two|three|four|five|six|seven|eight|nine|ten|"
    r"a couple of|several|a few|multiple)\s+times)\b"
)
_FRAGMENT = re.compile(
    r"^(?:(?:to|toward|towards)\s+(?:the|his|her|its|their)\s+)?(?:up|down|upward|downward|forward|"
    r"backward|left|right|side|front|back)(?:\s+side)?(?:\s+(?:a bit|slightly|again))?$"
)


@dataclass(frozen=True)
class Clause:
    text: str  # lower-case words of the clause
    start: float  # [0, 1] fraction of the motion where the clause begins
    end: float  # [0, 1] fraction where it ends


def normalise(text: str) -> str:
    text = text.lower().replace("’", "'").replace("-", " ")
    text = re.sub(r"[^a-z0-9',;.\s]", " ", text)
    text = re.sub(r"\.(\s|$)", ", ", text)
    return re.sub(r"\s+", " ", text).strip(" ,.")


def explicit_timing(text: str) -> tuple[float, float] | None:
    """A timing phrase inside a clause, as a fraction window of the motion, or None."""
    m = re.search(r"\bpart (\d+) of (\d+)\b", text)
    if m:
        k, n = int(m.group(1)), max(int(m.group(2)), 1)
        k = min(max(k, 1), n)
        return (k - 1) / n, k / n
    table = [
        (r"\bfirst half\b", (0.0, 0.5)),
        (r"\b(second|last|latter) half\b", (0.5, 1.0)),
        (r"\bfirst third\b", (0.0, 1 / 3)),
        (r"\b(middle|second) third\b", (1 / 3, 2 / 3)),
        (r"\b(last|final|third) third\b", (2 / 3, 1.0)),
        (r"\b(at|in|toward|towards) the (very )?(beginning|start)\b|\bat first\b|\binitially\b", (0.0, 0.4)),
        (r"\b(at|in|toward|towards) the (very )?end\b|\bat last\b|\bin the end\b", (0.6, 1.0)),
        (r"\bin the middle\b|\bhalfway\b|\bmidway\b", (0.3, 0.7)),
    ]
    for pattern, window in table:
        if re.search(pattern, text):
            return window
    return None


def timing_phrase(start: float, end: float) -> str:
    """Words for a fraction window that ``explicit_timing`` reads back ("" for the whole motion)."""
    if start <= 0.0 and end >= 1.0:
        return ""
    for n in (2, 3, 4, 5, 6):
        k = round(start * n)
        if abs(start * n - k) < 1e-6 and abs(end * n - (k + 1)) < 1e-6:
            if n == 2:
                return "in the first half" if k == 0 else "in the second half"
            return f"during part {k + 1} of {n}"
    return ""


def segments(text: str) -> list[str]:
    parts = [p.strip(" ,") for p in _SEQUENTIAL.split(normalise(text))]
    return [p for p in parts if p]


def clauses(text: str) -> list[Clause]:
    """Clauses with their time windows (fractions of the motion)."""
    segs = segments(text)
    n = max(len(segs), 1)
    out = []
    previous = ""
    for k, seg in enumerate(segs):
        pieces: list[str] = []
        for piece in _SIMULTANEOUS.split(seg):
            piece = piece.strip(" ,")
            if not piece:
                continue
            if pieces and _FRAGMENT.match(piece):  # "looks up and to the left": one clause
                pieces[-1] = f"{pieces[-1]} and {piece}"
            elif previous and _FRAGMENT.match(piece):  # "looks left, then right": the verb carries over
                pieces.append(f"{_verb(previous)} {piece}")
            else:
                pieces.append(piece)
        previous = pieces[-1] if pieces else previous
        for piece in pieces:
            window = explicit_timing(piece) or (k / n, (k + 1) / n)
            out.append(Clause(piece, window[0], window[1]))
    return out


def _verb(clause: str) -> str:
    """The words of a clause before its direction: "looks" of "a person looks to the left"."""
    words = clause.split()
    for i, w in enumerate(words):
        if w in ("to", "toward", "towards", "up", "down", "left", "right", "forward", "backward", "at", "over"):
            return " ".join(words[:i])
    return " ".join(words[:-1]) or clause


def count_in(text: str, default: int) -> int:
    m = _COUNT.search(text)
    if not m:
        return default
    word = m.group(2) or m.group(1)
    if word.isdigit():
        return max(1, min(int(word), 10))
    return NUMBERS.get(word, default)


def side_in(text: str) -> str | None:
    """'left', 'right', 'both' for the hand or arm a clause names, else None."""
    limb = r"(hand|arm|fist|palm|fingers?|thumb|wrist|index)"
    if re.search(rf"\b(both|two|each|either)\s+(of\s+(his|her|the|its|their)\s+)?{limb}s?\b", text):
        return "both"
    left = re.search(rf"\bleft\s+{limb}", text)
    right = re.search(rf"\bright\s+{limb}", text)
    if left and right:
        return "both"
    if left:
        return "left"
    if right:
        return "right"
    if re.search(r"\b(hands|arms|fists|palms)\b", text):
        return "both"
    return None


def speed_in(text: str) -> float:
    """Factor on durations: < 1 for quick, > 1 for slow motion words."""
    if re.search(r"\b(quick(ly)?|fast|rapid(ly)?|brisk(ly)?|vigorous(ly)?)\b", text):
        return 0.7
    if re.search(r"\b(slow(ly)?|gentl[ey]|calm(ly)?|gradual(ly)?)\b", text):
        return 1.5
    return 1.0


_IDIOMS = [
    (r"\bthumbs?\s*(up|down)\b", r"thumbs_\1"),
    (
        r"\b(pick|picks|picking|picked|give|gives|giving|gave|stand|stands|standing|stood|get|gets|getting|got|"
        r"sit|sits|sitting|sat|lie|lies|lying|lay|calm|calms|shut|shuts|end|ends|show|shows|wake|wakes)\s+(up|down)\b",
        r"\1_\2",
    ),
    (r"\bhold(s|ing)?\s+up\s+(\d|one|two|three|four|five)\s+fingers?\b", r"shows \2 fingers"),
]


def without_idioms(text: str) -> str:
    """``text`` with phrases whose "up"/"down" is no direction glued into one word ("thumbs_up")."""
    for pattern, repl in _IDIOMS:
        text = re.sub(pattern, repl, text)
    return text


def has(text: str, pattern: str) -> bool:
    return re.search(pattern, text) is not None
