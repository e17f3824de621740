"""Offline head: keyframes from the generator's head cues when it gave them, else from head words
(nod, shake, look left/right/up/down/around, tilt).

Cues are curves added together over their windows (a nod during a held look nods about the look),
sampled every ``KEY_EVERY`` frames; words give keys per clause.

Angles follow the head role's convention (degrees): pitch + down / - up, yaw + left, roll + right.
Each action fills its time window (the cue's, or its clause's): a held pose (look, tilt) eases in,
holds and eases back to neutral at the window's end (or holds to the end of a short motion); a
repeated one (nod, shake) swings ``count`` times, centred in its window.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from harmon.agents.offline.words import clauses, count_in, has, speed_in
from harmon.cues import HeadCue, MotionCues

NOD_PITCH = 15.0  # [deg] down
SHAKE_YAW = 45.0  # [deg]
LOOK_YAW = 50.0  # [deg]
LOOK_PITCH = 20.0  # [deg]
TILT_ROLL = 15.0  # [deg]
RANGE = {"pitch": 20.0, "yaw": 70.0, "roll": 20.0}  # [deg] the head role's ranges
NOD_PERIOD = 0.8  # [s] one nod, down and back up
SHAKE_PERIOD = 0.8  # [s] one shake, left and right
BOW_PERIOD = 1.5  # [s] one bow of the head: down, held, back up
KEY_EVERY = 2  # frames between keyframes of the generator's head cues
EASE = 0.4  # [s] to reach or leave a held pose
MIN_HOLD_TO_RETURN = 1.6  # [s] a held pose shorter than this stays to the window's end


@dataclass(frozen=True)
class Key:
    time: float  # [s]
    pitch: float  # [deg]
    yaw: float  # [deg]
    roll: float  # [deg]
    why: str


def _pose(text: str) -> tuple[float, float, float] | None:
    """(pitch, yaw, roll) of a held pose the clause asks for, or None."""
    pitch = yaw = roll = 0.0
    tilt = has(text, r"\b(tilt\w*|cock\w*|incline\w*|lean\w*\s+(his|her|its|the)\s+head|roll\w*)\b")
    left = has(text, r"\bleft\b")
    right = has(text, r"\bright\b")
    if tilt:
        roll = -TILT_ROLL if left and not right else TILT_ROLL
        return pitch, yaw, roll
    if has(text, r"\b(up|upward|upwards|sky|ceiling|above)\b|\b(rais\w*|lift\w*)\s+(his|her|its|the|their)\s+head"):
        pitch = -LOOK_PITCH
    elif has(
        text,
        r"\b(down|downward|downwards|floor|ground|feet|foot|toes|knees?|legs?|hands?)\b|\b(lower\w*|drop\w*|bow\w*)\s+(his|her|its|the|their)\s+head",
    ):
        pitch = LOOK_PITCH
    if left and not right:
        yaw = LOOK_YAW
    elif right and not left:
        yaw = -LOOK_YAW
    elif has(text, r"\b(behind|over (his|her|its|the) shoulder)\b"):
        yaw = LOOK_YAW + 15.0
    if pitch == yaw == 0.0:
        if has(text, r"\b(look\w*|glanc\w*|gaz\w*|star\w*|turn\w*)\b") and not has(
            text, r"\b(ahead|forward|straight)\b"
        ):
            return None if has(text, r"\baround\b") else (8.0, 0.0, 0.0)  # looking at something near
        return None
    return pitch, yaw, roll


def _held(what: str, t0: float, t1: float, pose: tuple[float, float, float], slow: float = 1.0) -> list[Key]:
    """Ease into the pose, hold it, and ease back to neutral by the window's end if there is time."""
    pitch, yaw, roll = pose
    ease = min(EASE * slow, 0.3 * (t1 - t0))
    keys = [Key(t0, 0.0, 0.0, 0.0, "neutral before")] if t0 > 0 else []
    keys.append(Key(t0 + ease, pitch, yaw, roll, f"{what}: reach the pose"))
    if (t1 - t0) >= MIN_HOLD_TO_RETURN:
        keys.append(Key(t1 - ease, pitch, yaw, roll, "hold"))
        keys.append(Key(t1, 0.0, 0.0, 0.0, "back to neutral"))
    return keys


def _swings(t0: float, t1: float, kind: str, count: int, slow: float = 1.0, peak: float | None = None) -> list[Key]:
    """``count`` nods (down by ``peak`` [deg]) or shakes (``peak`` to each side) centred in [t0, t1]."""
    period = (NOD_PERIOD if kind == "nod" else SHAKE_PERIOD) * slow
    nod = NOD_PITCH if peak is None else peak
    shake = SHAKE_YAW if peak is None else peak
    span = t1 - t0
    period = min(period, span / count) if count * period > span else period
    start = t0 + 0.5 * (span - count * period)
    keys = []
    for i in range(count):
        base = start + i * period
        if kind == "nod":
            keys += [
                Key(base, 0.0, 0.0, 0.0, "nod: start"),
                Key(base + 0.5 * period, nod, 0.0, 0.0, f"nod {i + 1} down"),
                Key(base + period, 0.0, 0.0, 0.0, "nod: up"),
            ]
        else:
            keys += [
                Key(base, 0.0, 0.0, 0.0, "shake: centre"),
                Key(base + 0.25 * period, 0.0, shake, 0.0, f"shake {i + 1}: left"),
                Key(base + 0.75 * period, 0.0, -shake, 0.0, f"shake {i + 1}: right"),
                Key(base + period, 0.0, 0.0, 0.0, "shake: centre"),
            ]
    return keys


def _look_around(t0: float, t1: float, yaw: float = LOOK_YAW) -> list[Key]:
    span = t1 - t0
    return [
        Key(t0, 0.0, 0.0, 0.0, "look around: start"),
        Key(t0 + 0.25 * span, 0.0, yaw, 0.0, "look around: left"),
        Key(t0 + 0.65 * span, 0.0, -yaw, 0.0, "look around: right"),
        Key(t1, 0.0, 0.0, 0.0, "look around: back to the front"),
    ]


def _from_words(text: str, duration: float, fps: float) -> list[Key]:
    keys: list[Key] = []
    for c in clauses(text):
        t0, t1 = c.start * duration, c.end * duration
        if t1 - t0 < 1.0 / fps:
            continue
        slow = speed_in(c.text)
        if re.search(r"\bnod", c.text):
            keys += _swings(t0, t1, "nod", count_in(c.text, 2), slow)
        elif re.search(r"\bshak\w*\b", c.text) and "hand" not in c.text:
            keys += _swings(t0, t1, "shake", count_in(c.text, 2), slow)
        elif re.search(r"\b(look|glanc|gaz|turn|scan|peer)\w*\s+around\b|\blooks? about\b", c.text):
            keys += _look_around(t0, t1)
        else:
            pose = _pose(c.text)
            if pose is not None:
                keys += _held(c.text, t0, t1, pose, slow)
    return keys


def _clamped(value: float, axis: str) -> float:
    return max(-RANGE[axis], min(RANGE[axis], value))


def _from_cues(cues: tuple[HeadCue, ...], duration: float, fps: float) -> list[Key]:
    """Keyframes of the head cues, each cue a curve over its own window at its peak angles; cues that
    overlap add up ("nods while looking left" nods about the look), clamped to the role's ranges."""
    t = np.arange(int(round(duration * fps)) + 1) / fps
    total = np.zeros((len(t), 3))  # pitch, yaw, roll [deg]
    active = np.zeros(len(t), dtype=bool)
    why: list[list[str]] = [[] for _ in t]
    for cue in cues:
        t0, t1 = max(cue.start, 0.0), min(cue.end, duration)
        if t1 <= t0:
            continue
        total += _curve(cue, t, t0, t1, duration)
        inside = (t >= t0 - EASE) & (t <= t1 + EASE)
        active |= inside
        for i in np.flatnonzero(inside):
            why[i].append(cue.phrase or cue.kind)
    for axis, name in enumerate(("pitch", "yaw", "roll")):
        total[:, axis] = np.clip(total[:, axis], -RANGE[name], RANGE[name])
    frames = [i for i in range(0, len(t), KEY_EVERY) if active[i]] + [len(t) - 1]
    return [Key(float(t[i]), float(total[i, 0]), float(total[i, 1]), float(total[i, 2]), _why(why[i])) for i in frames]


def _why(phrases: list[str]) -> str:
    return "; ".join(dict.fromkeys(phrases)) or "neutral"


def _curve(cue: HeadCue, t: np.ndarray, t0: float, t1: float, duration: float) -> np.ndarray:
    """(T, 3) [deg] pitch, yaw, roll of one cue over its window [t0, t1] [s]."""
    out = np.zeros((len(t), 3))
    n = cue.count or (1 if cue.kind in ("circle", "bow") else 2)
    if cue.kind in ("nod", "shake", "bow"):
        period = {"nod": NOD_PERIOD, "shake": SHAKE_PERIOD, "bow": BOW_PERIOD}[cue.kind]
        period = min(period, (t1 - t0) / n)
        begin = t0 + 0.5 * (t1 - t0 - n * period)
        u = np.clip((t - begin) / period, 0.0, float(n))  # cycles done
        cycle = u - np.floor(np.minimum(u, n - 1e-9))
        if cue.kind == "nod":
            out[:, 0] = _clamped(cue.pitch, "pitch") * 0.5 * (1.0 - np.cos(2.0 * np.pi * cycle))
        elif cue.kind == "shake":
            out[:, 1] = _clamped(cue.yaw, "yaw") * np.sin(2.0 * np.pi * cycle)
        else:
            out[:, 0] = _clamped(cue.pitch, "pitch") * np.interp(cycle, [0.0, 0.3, 0.65, 0.95, 1.0], [0, 1, 1, 0, 0])
        out[(t < begin) | (t > begin + n * period)] = 0.0
    elif cue.kind == "circle":  # toward the left shoulder, down, right, up
        w = _window(t, t0, t1, min(EASE, 0.2 * (t1 - t0)))
        phase = 2.0 * np.pi * n * np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
        out[:, 0] = w * cue.pitch * np.sin(phase)
        out[:, 1] = w * cue.yaw * np.cos(phase)
        out[:, 2] = -w * cue.roll * np.cos(phase)
    elif cue.kind == "look" and cue.direction == "around":
        span = t1 - t0
        times = [t0, t0 + 0.25 * span, t0 + 0.65 * span, t1]
        out[:, 1] = np.interp(t, times, [0.0, cue.yaw, -cue.yaw, 0.0])
    else:  # a held look or tilt: eased in, held, eased back (held to the end of a motion it ends)
        ease = min(EASE, 0.3 * (t1 - t0))
        w = _window(t, t0, t1, ease, fall=ease if t1 < duration - 1e-6 else 0.0)
        out += w[:, None] * np.array([cue.pitch, cue.yaw, cue.roll])
    return out


def _window(t: np.ndarray, t0: float, t1: float, rise: float, fall: float | None = None) -> np.ndarray:
    """(T,) 0 outside [t0, t1], 1 inside after ``rise`` [s] and before ``fall`` [s] (smooth steps)."""
    fall = rise if fall is None else fall
    up = np.clip((t - t0) / max(rise, 1e-6), 0.0, 1.0)
    down = np.clip((t1 - t) / max(fall, 1e-6), 0.0, 1.0) if fall > 0 else (t >= t0).astype(float)
    return _smooth(up) * _smooth(down)


def _smooth(x: np.ndarray) -> np.ndarray:
    return x * x * (3.0 - 2.0 * x)


def head_answer(text: str, num_frames: int, fps: float, cues: MotionCues | None = None) -> list[dict]:
    """The head role's JSON: from the generator's head ``cues`` when given, else from the words of
    the head-motion description ``text``."""
    duration = max((num_frames - 1) / fps, 1e-6)
    keys: list[Key] = [Key(0.0, 0.0, 0.0, 0.0, "neutral start")]
    if cues is not None:
        keys += _from_cues(cues.head, duration, fps)
    else:
        keys += _from_words(text, duration, fps)
    out: dict[int, dict] = {}
    for k in sorted(keys, key=lambda k: k.time):
        frame = int(round(min(max(k.time, 0.0), duration) * fps))
        out[frame] = {
            "keyframe": frame,
            "reasoning": k.why,
            "head_pitch": round(k.pitch, 2),
            "head_yaw": round(k.yaw, 2),
            "head_roll": round(k.roll, 2),
        }
    return [out[f] for f in sorted(out)]
