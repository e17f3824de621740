"""Head cues (nod, shake, look, tilt, circles, bows): their natural timing and peak angles, shown by the neck.

Angles follow the head agent's convention: pitch + looks down, yaw + looks left, roll + tilts
toward the right shoulder; they equal the neck channel's (roll, pitch, yaw) signs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from harmon.cues import HeadCue
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.timing import envelope, keys

NOD_PERIOD = 0.55  # [s]
SHAKE_PERIOD = 0.65  # [s]
CIRCLE_PERIOD = 2.0  # [s] one circle of the head
CIRCLE = (14.0, 8.0, 14.0)  # [deg] (pitch, yaw, roll) swing of a head circle
BOW_PERIOD = 1.5  # [s] one bow of the head: down, held, up
BOW = 20.0  # [deg] pitch of a bow of the head
LOOK = {"left": (0.0, 50.0), "right": (0.0, -50.0), "up": (-20.0, 0.0), "down": (25.0, 0.0), "back": (0.0, 65.0)}
LOOK_AROUND = 50.0  # [deg] yaw to each side
TILT = 16.0  # [deg]


@dataclass(frozen=True)
class HeadBehaviour:
    """How one head cue is timed and shown."""

    natural: Callable[[HeadCue], float]  # [s] natural duration
    peak: Callable[[HeadCue], tuple[float, float, float]]  # (pitch, yaw, roll) [deg] at its peak
    apply: Callable[[HeadCue, PoseBuffer], None]  # adds the cue to the neck channel
    period: float | None = None  # [s] of one repetition; None: a pose held across its block
    least: int = 2  # repetitions when none are said (fewer when the window is short)

    def resolve(self, cue: HeadCue, start: float, end: float) -> HeadCue:
        """The cue placed on [start, end], its repetitions (when unset) and peak angles filled in."""
        count = cue.count
        if self.period is not None and count is None:
            count = int(np.clip((end - start - 0.5) // self.period, self.least, 8))
        pitch, yaw, roll = self.peak(cue)
        return replace(cue, start=start, end=end, count=count, pitch=pitch, yaw=yaw, roll=roll)


def _angles(cue: HeadCue) -> np.ndarray:
    return np.deg2rad([cue.roll, cue.pitch, cue.yaw])


def _swings(first: tuple[float, float], second: tuple[float, float]) -> Callable[[HeadCue, PoseBuffer], None]:
    """Repeated swings: each period has two keys, (time, value) as fractions of the period and the peak."""
    (t_a, v_a), (t_b, v_b) = first, second

    def apply(cue: HeadCue, buf: PoseBuffer) -> None:
        n = cue.count or 2
        period = (cue.end - cue.start - 0.4) / n
        times, values = [cue.start], [0.0]
        for j in range(n):
            t0 = cue.start + 0.2 + j * period
            times += [t0 + t_a * period, t0 + t_b * period]
            values += [v_a, v_b]
        times.append(cue.end)
        values.append(0.0)
        buf.neck += keys(buf.t, times, values)[:, None] * _angles(cue)[None]

    return apply


def _hold(cue: HeadCue, buf: PoseBuffer) -> None:
    span = cue.end - cue.start
    w = envelope(buf.t, cue.start, cue.end, min(0.45, 0.3 * span))
    buf.neck += w[:, None] * _angles(cue)[None]
    if cue.direction == "back":
        buf.spine[:, 2] += w * np.deg2rad(30.0)


def _look(cue: HeadCue, buf: PoseBuffer) -> None:
    if cue.direction != "around":
        _hold(cue, buf)
        return
    span = cue.end - cue.start
    times = [cue.start] + [cue.start + f * span for f in (0.3, 0.45, 0.75, 0.85)] + [cue.end]
    buf.neck[:, 2] += keys(buf.t, times, [0, 1, 1, -1, -1, 0]) * _angles(cue)[2]


def _look_peak(cue: HeadCue) -> tuple[float, float, float]:
    if cue.direction == "around":
        return 0.0, LOOK_AROUND, 0.0
    pitch, yaw = LOOK.get(cue.direction or "forward", (0.0, 0.0))
    return pitch, yaw, 0.0


def _repeats(period: float, least: int = 2) -> Callable[[HeadCue], float]:
    return lambda cue: 0.5 + (cue.count or least) * period


def circle_phase(t: np.ndarray, start: float, end: float, count: int) -> tuple[np.ndarray, np.ndarray]:
    """(weight, phase [rad]) over ``t`` of ``count`` head circles on [start, end] [s]: toward the left
    shoulder at phase 0, down at pi/2, right at pi, up at 3 pi/2; the weight eases in and out."""
    span = max(end - start, 1e-3)
    w = envelope(t, start, end, min(0.35, 0.2 * span))
    return w, 2.0 * np.pi * count * np.clip((t - start) / span, 0.0, 1.0)


def _circles(cue: HeadCue, buf: PoseBuffer) -> None:
    """The head rolls round, ``count`` times: pitch (down +) and roll (right +) a quarter turn apart."""
    w, phase = circle_phase(buf.t, cue.start, cue.end, cue.count or 1)
    buf.neck[:, 1] += w * np.deg2rad(cue.pitch) * np.sin(phase)
    buf.neck[:, 0] -= w * np.deg2rad(cue.roll) * np.cos(phase)
    buf.neck[:, 2] += w * np.deg2rad(cue.yaw) * np.cos(phase)


def _bows(cue: HeadCue, buf: PoseBuffer) -> None:
    """``count`` bows of the head: down, held a moment, back up."""
    n = cue.count or 1
    period = (cue.end - cue.start - 0.2) / n
    times, values = [cue.start], [0.0]
    for j in range(n):
        t0 = cue.start + 0.1 + j * period
        times += [t0 + 0.32 * period, t0 + 0.6 * period, t0 + 0.92 * period]
        values += [1.0, 1.0, 0.0]
    buf.neck[:, 1] += keys(buf.t, times, values) * np.deg2rad(cue.pitch)


NOD = HeadBehaviour(
    natural=_repeats(NOD_PERIOD),
    peak=lambda cue: (15.0, 0.0, 0.0),
    apply=_swings((0.45, 1.0), (1.0, -0.15)),
    period=NOD_PERIOD,
)
SHAKE = HeadBehaviour(
    natural=_repeats(SHAKE_PERIOD),
    peak=lambda cue: (0.0, 30.0, 0.0),
    apply=_swings((0.25, 1.0), (0.75, -1.0)),
    period=SHAKE_PERIOD,
)
LOOK_TO = HeadBehaviour(
    natural=lambda cue: 3.2 if cue.direction == "around" else 2.2,
    peak=_look_peak,
    apply=_look,
)
CIRCLE_HEAD = HeadBehaviour(
    natural=_repeats(CIRCLE_PERIOD, 1),
    peak=lambda cue: CIRCLE,
    apply=_circles,
    period=CIRCLE_PERIOD,
    least=1,
)
BOW_HEAD = HeadBehaviour(
    natural=_repeats(BOW_PERIOD, 1),
    peak=lambda cue: (BOW, 0.0, 0.0),
    apply=_bows,
    period=BOW_PERIOD,
    least=1,
)
TILT_TO = HeadBehaviour(
    natural=lambda cue: 2.2,
    peak=lambda cue: (0.0, 0.0, -TILT if cue.direction == "left" else TILT),
    apply=_hold,
)
