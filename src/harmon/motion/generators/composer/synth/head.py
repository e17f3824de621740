"""Head cues (nod, shake, look, tilt): their natural timing and peak angles, shown by the neck.

Angles follow the head agent's convention: pitch + looks down, yaw + looks left, roll + tilts
toward the right shoulder; they equal the neck channel's (roll, pitch, yaw) signs.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harmon.motion.generators.composer.plan import HeadCue
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.timing import envelope, keys

NOD_PERIOD = 0.55  # [s]
SHAKE_PERIOD = 0.65  # [s]
LOOK = {"left": (0.0, 50.0), "right": (0.0, -50.0), "up": (-20.0, 0.0), "down": (25.0, 0.0), "back": (0.0, 65.0)}
TILT = 16.0  # [deg]


def peak(cue: HeadCue) -> HeadCue:
    """The cue with its peak angles filled in from its kind and direction."""
    if cue.kind == "nod":
        return replace(cue, pitch=15.0, yaw=0.0, roll=0.0)
    if cue.kind == "shake":
        return replace(cue, pitch=0.0, yaw=30.0, roll=0.0)
    if cue.kind == "tilt":
        return replace(cue, pitch=0.0, yaw=0.0, roll=-TILT if cue.direction == "left" else TILT)
    if cue.direction == "around":
        return replace(cue, pitch=0.0, yaw=50.0, roll=0.0)
    pitch, yaw = LOOK.get(cue.direction or "forward", (0.0, 0.0))
    return replace(cue, pitch=pitch, yaw=yaw, roll=0.0)


def natural(cue: HeadCue) -> float:
    """[s] natural duration of a cue."""
    if cue.kind == "nod":
        return 0.5 + (cue.count or 2) * NOD_PERIOD
    if cue.kind == "shake":
        return 0.5 + (cue.count or 2) * SHAKE_PERIOD
    if cue.kind == "look" and cue.direction == "around":
        return 3.2
    return 2.2


def resolve(cue: HeadCue, start: float, end: float) -> HeadCue:
    """The cue placed on [start, end] with its count (for nods and shakes) resolved."""
    span = end - start
    count = cue.count
    if cue.kind in ("nod", "shake") and count is None:
        period = NOD_PERIOD if cue.kind == "nod" else SHAKE_PERIOD
        count = int(np.clip((span - 0.5) // period, 2, 8))
    return peak(replace(cue, start=start, end=end, count=count))


def apply(cue: HeadCue, buf: PoseBuffer) -> None:
    """Add one cue to the neck channel (roll, pitch, yaw) [rad]."""
    t = buf.t
    span = cue.end - cue.start
    angles = np.deg2rad([cue.roll, cue.pitch, cue.yaw])
    if cue.kind in ("nod", "shake"):
        n = cue.count or 2
        times, values = [cue.start], [0.0]
        period = (span - 0.4) / n
        for j in range(n):
            t0 = cue.start + 0.2 + j * period
            if cue.kind == "nod":
                times += [t0 + 0.45 * period, t0 + period]
                values += [1.0, -0.15]
            else:
                times += [t0 + 0.25 * period, t0 + 0.75 * period]
                values += [1.0, -1.0]
        times.append(cue.end)
        values.append(0.0)
        buf.neck += keys(t, times, values)[:, None] * angles[None]
        return
    if cue.kind == "look" and cue.direction == "around":
        w = keys(
            t,
            [
                cue.start,
                cue.start + 0.3 * span,
                cue.start + 0.45 * span,
                cue.start + 0.75 * span,
                cue.start + 0.85 * span,
                cue.end,
            ],
            [0, 1, 1, -1, -1, 0],
        )
        buf.neck[:, 2] += w * angles[2]
        return
    w = envelope(t, cue.start, cue.end, min(0.45, 0.3 * span))
    buf.neck += w[:, None] * angles[None]
    if cue.kind == "look" and cue.direction == "back":
        buf.spine[:, 2] += w * np.deg2rad(30.0)
