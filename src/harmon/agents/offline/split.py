"""Offline split: head clauses, finger-gesture clauses and the rest, each as "a person ...".

With the generator's cues, the head and hand parts are those cues in words (with their times): the
editing agents then read what the generator read, and nothing is parsed twice.
"""

from __future__ import annotations

import itertools
import re

from harmon.agents.offline.words import Clause, clauses, explicit_timing, timing_phrase
from harmon.agents.schemas import NOTHING
from harmon.cues import HandCue, HeadCue, MotionCues

_SUBJECT = re.compile(
    r"^(?:(?:a|the|this|that)\s+)?(?:person|man|woman|human|robot|humanoid|figure|guy|lady|boy|girl|"
    r"individual|character|subject|actor|someone|somebody|he|she|it|they)\b\s*(?:(?:is|are)\s+)?"
)
_HEAD_WORDS = r"(head|chin|face|gaze|eyes)"
HEAD = re.compile(
    r"\bnod(s|ding|ded)?\b|\bshak\w*\s+(?:(?:his|her|its|their|the)\s+)?head\b|"
    r"\b(look|looks|looking|looked|glanc\w*|gaz\w*|star(?:e|es|ing|ed)|peek\w*|peer\w*)\b|"
    rf"\b(tilt\w*|turn\w*|rotat\w*|twist\w*|bob\w*|lower\w*|rais\w*|lift\w*|tip\w*|cock\w*|"
    rf"roll\w*|swivel\w*|incline\w*|bow\w*|drop\w*)\s+(?:(?:his|her|its|their|the)\s+)?{_HEAD_WORDS}\b|"
    rf"\b{_HEAD_WORDS}\s+(turn|tilt|nod|shake|look)\w*\b"
)
GESTURE = re.compile(
    r"\bthumbs?\s*(up|down)\b|\bv\s*sign\b|\bpeace\b|\bvictory\b|\bfists?\b|\bclench\w*\b|"
    r"\bpoint\w*\b|\bopen\s+(hand|hands|palm|palms)\b|\bspread\w*\s+(the\s+|his\s+|her\s+)?fingers\b|"
    r"\bok(ay)?\s*(sign|gesture)?\b|\bhand\s*shake\b|\bshak\w*\s+hands?\b|\bgrab\w*\b|\bgrasp\w*\b|"
    r"\bgrip\w*\b|\bhold\w*\s+(?:a|an|the|some|something|it|them|onto|objects?)\b|\bpick\w*\s+up\b|"
    r"\bcatch\w*\b|\bclutch\w*\b|\bcount(?:s|ing|ed)?\b|"
    r"\bshow\w*\s+(\d|one|two|three|four|five)\s+fingers?\b|\bfingers?\b|\bpunch\w*\b|\bshaka\b|"
    r"\bcall\s+me\b|\brock\s+(sign|on)\b|\bhigh\s+five\b"
)


def _sentence(clause: Clause, add_timing: bool) -> str:
    text = _SUBJECT.sub("", clause.text).strip()
    if add_timing and explicit_timing(text) is None:
        when = timing_phrase(clause.start, clause.end)
        text = f"{text} {when}".strip()
    return f"a person {text}"


def _join(sentences: list[tuple[Clause, str]]) -> str:
    """One "a person ..." sentence; clauses of later segments follow a ", then"."""
    if not sentences:
        return NOTHING
    text = sentences[0][1]
    for (before, _), (clause, sentence) in itertools.pairwise(sentences):
        glue = ", then " if clause.start > before.start else ", "
        text += glue + sentence.removeprefix("a person ")
    return text


def _starts_with_head_motion(text: str) -> bool:
    rest = re.sub(r"^(?:\w+ly\s+)+", "", _SUBJECT.sub("", text).strip())
    return HEAD.match(rest) is not None


def is_head_clause(text: str) -> bool:
    return HEAD.search(text) is not None


def is_gesture_clause(text: str) -> bool:
    return GESTURE.search(text) is not None


HEAD_VERBS = {
    "nod": "nods",
    "shake": "shakes the head",
    "look": "looks",
    "tilt": "tilts the head",
    "circle": "circles the head",
    "bow": "bows the head",
}


def _said(cue: HeadCue | HandCue) -> str:
    """One cue in words: "looks left from 2.6 s to 4.8 s", "shows thumbs up with the left hand ..."."""
    if isinstance(cue, HeadCue):
        what = HEAD_VERBS.get(cue.kind, cue.kind) + (f" {cue.direction}" if cue.direction else "")
        what += f" {cue.count} times" if cue.count else ""
    else:
        hand = "both hands" if cue.side == "both" else f"the {cue.side} hand"
        if cue.gesture == "count":
            what = "counts on the fingers" + (f" to {cue.count}" if cue.count else "")
        elif cue.gesture == "fingers":
            what = f"shows {cue.count or 1} fingers"
        else:
            what = f"shows {cue.gesture.replace('_', ' ')}"
        what += f" with {hand}"
    return f"{what} from {cue.start:.1f} s to {cue.end:.1f} s"


def _cued(cues: tuple[HeadCue, ...] | tuple[HandCue, ...]) -> str:
    return "a person " + ", ".join(_said(c) for c in cues) if cues else NOTHING


def split_answer(text: str, cues: MotionCues | None = None) -> dict[str, str]:
    """The split role's JSON for ``text``; the head and hand parts from ``cues`` when given."""
    parts = clauses(text)
    head, hand, body = [], [], []
    for c in parts:
        if is_head_clause(c.text) and not re.search(r"\b(hand|arm|fist|finger)s?\b", c.text):
            head.append((c, _sentence(c, add_timing=True)))
            if _starts_with_head_motion(c.text):
                continue  # "looks left": the head's alone; "lifts a foot to look at it": the body's too
        if is_gesture_clause(c.text):
            hand.append((c, _sentence(c, add_timing=True)))
        body.append((c, _sentence(c, add_timing=False)))
    if cues is not None:
        return {"head_motion": _cued(cues.head), "hand_motion": _cued(cues.hands), "body_motion": _join(body)}
    return {"head_motion": _join(head), "hand_motion": _join(hand), "body_motion": _join(body)}


def body_part(text: str) -> str:
    """The body description the split role gives for ``text`` (what classify judges)."""
    return split_answer(text)["body_motion"].strip() or NOTHING
