"""Offline fingers: hand poses from the generator's hand cues when it gave them, else from gesture
words; one pose per interval between sampled frames.

Bends are degrees (0 straight, 90 fully bent) for thumb, index, middle, ring, pinky, plus the
thumb's rotation. A gesture fills the intervals that overlap its time window (the cue's, or its
clause's) by at least half; counting on the fingers raises one more finger per interval. A hand
no gesture names stays open.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from harmon.agents.offline.words import clauses, count_in, side_in
from harmon.agents.schemas import FINGERS, SIDES
from harmon.cues import HandCue, MotionCues


@dataclass(frozen=True)
class Pose:
    name: str
    thumb_rot: str  # inward | outward
    bends: tuple[float, float, float, float, float]  # [deg] thumb, index, middle, ring, pinky


OPEN = Pose("open hand", "outward", (0, 0, 0, 0, 0))
THUMBS_UP = Pose("thumbs up", "outward", (0, 90, 90, 90, 90))
V_SIGN = Pose("V sign", "inward", (90, 0, 0, 90, 90))
OK_SIGN = Pose("OK sign", "inward", (45, 60, 0, 0, 0))
POINTING = Pose("pointing", "inward", (90, 0, 90, 90, 90))
HANDSHAKE = Pose("handshake", "outward", (20, 30, 30, 30, 30))
FIST = Pose("fist", "inward", (60, 90, 90, 90, 90))
GRASP = Pose("grasp", "inward", (50, 60, 60, 60, 60))
# (pattern, pose); the first match wins, so specific gestures come before general words
GESTURES: list[tuple[str, Pose]] = [
    (r"\bthumbs?\s*(up|down)\b", THUMBS_UP),
    (r"\bv\s*sign\b|\bpeace\b|\bvictory\b|\btwo fingers\b", V_SIGN),
    (r"\bok(ay)?\s*(sign|gesture)\b|\bok\b", OK_SIGN),
    (r"\bshaka\b|\bcall me\b", Pose("shaka", "outward", (0, 90, 90, 90, 0))),
    (r"\brock\s+(sign|on)\b|\bhorns\b", Pose("horns", "inward", (90, 0, 90, 90, 0))),
    (r"\bpoint\w*\b|\bindex finger\b", POINTING),
    (r"\bhand\s*shake\b|\bshak\w*\s+hands?\b", HANDSHAKE),
    (r"\bfists?\b|\bclench\w*\b|\bpunch\w*\b|\bbox\w*\b", FIST),
    (
        r"\bgrab\w*\b|\bgrasp\w*\b|\bgrip\w*\b|\bhold\w*\s+(a|an|the|some|something|it|them|onto|objects?)\b|"
        r"\bpick\w*\s+up\b|\bcatch\w*\b|\bclutch\w*\b|\bcarr(y|ies)\b",
        GRASP,
    ),
    (r"\bopen\b|\bspread\w*\b|\bhigh\s+five\b|\bstraight\b|\bwave\w*\b|\bflat\b", OPEN),
]
# the pose of each gesture a generator's hand cue names ("count" and "fingers" raise fingers)
GESTURE_POSES: dict[str, Pose | None] = {
    "thumbs_up": THUMBS_UP,
    "thumbs_down": THUMBS_UP,
    "fist": FIST,
    "v_sign": V_SIGN,
    "point": POINTING,
    "ok": OK_SIGN,
    "open": OPEN,
    "grab": GRASP,
    "handshake": HANDSHAKE,
    "count": None,
    "fingers": None,
}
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


def fingers_answer(text: str, num_frames: int, num_sampled: int, cues: MotionCues | None = None) -> list[dict]:
    """The fingers role's JSON: from the generator's hand ``cues`` when given, else from the words of
    the hand-motion description ``text``."""
    intervals = max(num_sampled - 1, 1)
    poses = [{side: OPEN for side in SIDES} for _ in range(intervals)]
    if cues is not None:
        for cue in cues.hands:
            _pose_cue(poses, cue, cues.duration)
        return [_entry(i, p) for i, p in enumerate(poses)]
    last_side = "right"
    for c in clauses(text):
        side = side_in(c.text) or last_side
        if side == "both" and _HANDSHAKE.search(c.text) and not re.search(r"\bboth\b", c.text):
            side = last_side  # "shakes hands with someone": one hand, the right unless another was named
        last_side = side if side != "both" else last_side
        sides = SIDES if side == "both" else (side,)
        chosen = _intervals(intervals, c.start, c.end)
        if _COUNTING.search(c.text) and not _SHOW_N.search(c.text):
            _count_up(poses, chosen, sides, count_in(c.text, 0) or _count_to(c.text) or len(chosen))
            continue
        pose = _gesture(c.text)
        if pose is None:
            continue
        for i in chosen:
            for s in sides:
                poses[i][s] = pose
    return [_entry(i, p) for i, p in enumerate(poses)]


def _intervals(intervals: int, start: float, end: float) -> list[int]:
    """The intervals a window [start, end] (fractions of the motion) covers by half or more, else
    the one holding its middle."""
    chosen = [i for i in range(intervals) if _overlap(i / intervals, (i + 1) / intervals, start, end) >= 0.5]
    return chosen or [min(max(int((start + end) / 2 * intervals), 0), intervals - 1)]


def _count_up(poses: list[dict[str, Pose]], chosen: list[int], sides: tuple[str, ...], upto: int) -> None:
    """One more raised finger per interval, up to ``upto``."""
    for k, i in enumerate(chosen):
        n = 1 + round(k * (upto - 1) / max(len(chosen) - 1, 1)) if len(chosen) > 1 else upto
        for s in sides:
            poses[i][s] = counting_pose(n)


def _pose_cue(poses: list[dict[str, Pose]], cue: HandCue, duration: float) -> None:
    """Put one hand cue's gesture on its hand(s) in the intervals of its window."""
    if cue.gesture not in GESTURE_POSES:
        return
    sides = tuple(SIDES) if cue.side == "both" else (cue.side,)
    span = max(duration, 1e-6)
    chosen = _intervals(len(poses), cue.start / span, cue.end / span)
    if cue.gesture == "count":
        _count_up(poses, chosen, sides, cue.count or len(chosen))
        return
    pose = GESTURE_POSES[cue.gesture] or counting_pose(cue.count or 1)
    for i in chosen:
        for s in sides:
            poses[i][s] = pose


def _count_to(text: str) -> int:
    m = re.search(r"\b(?:to|up to)\s+(\d|one|two|three|four|five)\b", text)
    if not m:
        return 0
    word = m.group(1)
    return int(word) if word.isdigit() else _WORDS[word]


def _overlap(a0: float, a1: float, b0: float, b1: float) -> float:
    """Share of [a0, a1] covered by [b0, b1]."""
    return max(0.0, min(a1, b1) - max(a0, b0)) / max(a1 - a0, 1e-9)
