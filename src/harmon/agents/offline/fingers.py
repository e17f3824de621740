"""Offline fingers: hand poses from gesture words, one per interval between sampled frames.

Bends are degrees (0 straight, 90 fully bent) for thumb, index, middle, ring, pinky, plus the
thumb's rotation. A gesture fills the intervals that overlap its clause's time window by at
least half; counting on the fingers raises one more finger per interval. A hand no gesture
names stays open.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from harmon.agents.offline.words import clauses, count_in, side_in
from harmon.agents.schemas import FINGERS, SIDES


@dataclass(frozen=True)
class Pose:
    name: str
    thumb_rot: str  # inward | outward
    bends: tuple[float, float, float, float, float]  # [deg] thumb, index, middle, ring, pinky


OPEN = Pose("open hand", "outward", (0, 0, 0, 0, 0))
# (pattern, pose); the first match wins, so specific gestures come before general words
GESTURES: list[tuple[str, Pose]] = [
    (r"\bthumbs?\s*(up|down)\b", Pose("thumbs up", "outward", (0, 90, 90, 90, 90))),
    (r"\bv\s*sign\b|\bpeace\b|\bvictory\b|\btwo fingers\b", Pose("V sign", "inward", (90, 0, 0, 90, 90))),
    (r"\bok(ay)?\s*(sign|gesture)\b|\bok\b", Pose("OK sign", "inward", (45, 60, 0, 0, 0))),
    (r"\bshaka\b|\bcall me\b", Pose("shaka", "outward", (0, 90, 90, 90, 0))),
    (r"\brock\s+(sign|on)\b|\bhorns\b", Pose("horns", "inward", (90, 0, 90, 90, 0))),
    (r"\bpoint\w*\b|\bindex finger\b", Pose("pointing", "inward", (90, 0, 90, 90, 90))),
    (r"\bhand\s*shake\b|\bshak\w*\s+hands?\b", Pose("handshake", "outward", (20, 30, 30, 30, 30))),
    (r"\bfists?\b|\bclench\w*\b|\bpunch\w*\b|\bbox\w*\b", Pose("fist", "inward", (60, 90, 90, 90, 90))),
    (
        r"\bgrab\w*\b|\bgrasp\w*\b|\bgrip\w*\b|\bhold\w*\s+(a|an|the|some|something|it|them|onto|objects?)\b|"
        r"\bpick\w*\s+up\b|\bcatch\w*\b|\bclutch\w*\b|\bcarr(y|ies)\b",
        Pose("grasp", "inward", (50, 60, 60, 60, 60)),
    ),
    (
        r"\bopen\b|\bspread\w*\b|\bhigh\s+five\b|\bstraight\b|\bwave\w*\b|\bflat\b",
        Pose("open hand", "outward", (0, 0, 0, 0, 0)),
    ),
]
_HANDSHAKE = re.compile(r"\bhand\s*shake\b|\bshak\w*\s+hands?\b")
_COUNTING = re.compile(r"\bcount(s|ing|ed)?\b")
_SHOW_N = re.compile(
    r"\bshow\w*\s+(\d|one|two|three|four|five)\s+fingers?\b|\bholds? up\s+(\d|one|two|three|four|five)\s+fingers?\b"
)
_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5}


def counting_pose(n: int) -> Pose:
    """n raised fingers (1..5): index first, then middle, ring, pinky, then the thumb."""
    n = min(max(n, 0), 5)
    bends = [90.0, 90.0, 90.0, 90.0, 90.0]
    for i in range(min(n, 4)):
        bends[1 + i] = 0.0
    if n == 5:
        bends[0] = 0.0
    return Pose(f"{n} fingers", "outward" if n == 5 else "inward", tuple(bends))  # type: ignore[arg-type]


def _gesture(text: str) -> Pose | None:
    m = _SHOW_N.search(text)
    if m:
        word = m.group(1) or m.group(2)
        return counting_pose(int(word) if word.isdigit() else _WORDS[word])
    for pattern, pose in GESTURES:
        if re.search(pattern, text):
            return pose
    return None


def _entry(interval: int, poses: dict[str, Pose]) -> dict:
    entry: dict = {"frame": [interval, interval + 1]}
    entry["reasoning"] = "; ".join(f"{side} hand: {poses[side].name}" for side in SIDES)
    for side in SIDES:
        pose = poses[side]
        entry[f"{side}_thumb_rot"] = pose.thumb_rot
        for finger, bend in zip(FINGERS, pose.bends):
            entry[f"{side}_{finger}"] = float(bend)
    return entry


def fingers_answer(text: str, num_frames: int, num_sampled: int) -> list[dict]:
    """The fingers role's JSON for the hand-motion description ``text``."""
    intervals = max(num_sampled - 1, 1)
    poses = [{side: OPEN for side in SIDES} for _ in range(intervals)]
    last_side = "right"
    for c in clauses(text):
        side = side_in(c.text) or last_side
        if side == "both" and _HANDSHAKE.search(c.text) and not re.search(r"\bboth\b", c.text):
            side = last_side  # "shakes hands with someone": one hand, the right unless another was named
        last_side = side if side != "both" else last_side
        sides = SIDES if side == "both" else (side,)
        chosen = [i for i in range(intervals) if _overlap(i / intervals, (i + 1) / intervals, c.start, c.end) >= 0.5]
        if not chosen:  # a short window: the interval holding its middle
            chosen = [min(int((c.start + c.end) / 2 * intervals), intervals - 1)]
        if _COUNTING.search(c.text) and not _SHOW_N.search(c.text):
            upto = count_in(c.text, 0) or _count_to(c.text) or len(chosen)
            for k, i in enumerate(chosen):
                n = 1 + round(k * (upto - 1) / max(len(chosen) - 1, 1)) if len(chosen) > 1 else upto
                for s in sides:
                    poses[i][s] = counting_pose(n)
            continue
        pose = _gesture(c.text)
        if pose is None:
            continue
        for i in chosen:
            for s in sides:
                poses[i][s] = pose
    return [_entry(i, p) for i, p in enumerate(poses)]


def _count_to(text: str) -> int:
    m = re.search(r"\b(?:to|up to)\s+(\d|one|two|three|four|five)\b", text)
    if not m:
        return 0
    word = m.group(1)
    return int(word) if word.isdigit() else _WORDS[word]


def _overlap(a0: float, a1: float, b0: float, b1: float) -> float:
    """Share of [a0, a1] covered by [b0, b1]."""
    return max(0.0, min(a1, b1) - max(a0, b0)) / max(a1 - a0, 1e-9)
