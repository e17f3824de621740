"""Losing balance and catching it: being pushed, stumbling or tripping, dodging.

The trunk is jolted the way the body is thrown, the arms fly out, and quick recovery steps carry
the body in that direction before it settles.
"""

from __future__ import annotations

import numpy as np

from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.armkit import gesture, named
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import LEFT, RIGHT, PoseBuffer
from harmon.motion.generators.composer.synth.gait import GAITS, StepWindow, take_steps
from harmon.motion.generators.composer.synth.locomotion import HEADING, write_path
from harmon.motion.generators.composer.synth.timing import keys

JOLT = {  # (roll, pitch) [deg] of the trunk thrown toward each direction of travel
    "forward": (0.0, 20.0),
    "backward": (0.0, -16.0),
    "left": (-14.0, 0.0),
    "right": (14.0, 0.0),
}


def _apply(a: Action, buf: PoseBuffer, ctx: Context, stumble: bool) -> None:
    """``stumble``: the body trips by itself, else it is pushed."""
    span = a.duration
    direction = a.direction if a.direction in JOLT else ("forward" if stumble else "backward")
    hit = a.start + min(0.35, 0.2 * span)
    size = float(np.clip(a.scale, 0.5, 1.5)) * ctx.jitter(a, 0.08)
    roll, pitch = JOLT[direction]
    jolt = keys(buf.t, [hit, hit + 0.15, hit + 0.75, a.end], [0.0, 1.0, 0.35, 0.0]) * size
    buf.add_trunk(jolt, roll=roll, pitch=pitch)
    buf.neck[:, 1] -= 0.4 * np.deg2rad(pitch) * jolt
    for side in (LEFT, RIGHT):
        fling = named("diagonal_up" if direction != "backward" else "forward", side)
        gesture(buf, side, a.start, a.end, [(hit + 0.2, fling), (hit + 0.6, fling)])
    distance = (a.distance or (0.7 if stumble else 0.45)) * size
    t0, t1 = hit + 0.08, min(a.end - 0.05, hit + 0.08 + (1.1 if stumble else 0.85))
    gait = GAITS["recover"]
    speed = write_path(buf, t0, t1, distance, HEADING[direction], 0.0, 0.2)
    window = StepWindow(t0, t1, gait, float(np.clip(speed / gait.speed, 0.5, 2.0)))
    lead = {"left": LEFT, "right": RIGHT}.get(direction, int(ctx.rng(a).integers(2)))
    nxt = ctx.next_locomotion_start(a)
    take_steps(buf, window, lead, nxt is None or nxt > a.end + 0.3)
    ctx.windows.append(window)


def _dodge(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    """Duck and lean away, then come back."""
    span = a.duration
    w = keys(buf.t, [a.start, a.start + 0.3 * span, a.start + 0.6 * span, a.end], [0.0, 1.0, 1.0, 0.0])
    side = -1.0 if a.direction == "right" else 1.0
    buf.add_pelvis(w, dz=-0.15, dy=0.08 * side)
    buf.add_trunk(w, roll=-15.0 * side, pitch=15.0)


PUSHED = Behaviour(lambda a: 2.2, lambda a, buf, ctx: _apply(a, buf, ctx, stumble=False), min_duration=1.2)
STUMBLE = Behaviour(lambda a: 2.4, lambda a, buf, ctx: _apply(a, buf, ctx, stumble=True), min_duration=1.2)
DODGE = Behaviour(lambda a: 1.6, _dodge, min_duration=0.8)
