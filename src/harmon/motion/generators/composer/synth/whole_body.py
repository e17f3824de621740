"""Whole-body postures over planted feet: bow, squat / sit / kneel / crouch, standing up, bending,
leaning, twisting the torso, swaying, and standing still."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.armkit import gesture, hold_keys, named, tempo
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import LEFT, RIGHT, PoseBuffer
from harmon.motion.generators.composer.synth.timing import envelope, keys

# depth [m], hips back [m], pelvis pitch [deg], trunk pitch [deg], hold [s], arms forward
SQUATS = {
    "squat": (0.36, 0.12, 25.0, -2.0, 0.35, True),
    "crouch": (0.4, 0.1, 30.0, 15.0, 1.0, True),
    "sit": (0.45, 0.24, 28.0, -8.0, 1.6, False),
    "kneel": (0.5, 0.05, 10.0, -8.0, 1.6, False),
}
DOWN = 0.9  # [s] going down (and up again)


def _shape(a: Action, shape: str) -> str:
    return a.style if a.style in SQUATS else shape


def _squat_natural(a: Action, shape: str) -> float:
    _depth, _, _, _, hold, _ = SQUATS[_shape(a, shape)]
    hold = a.hold if a.hold is not None else hold
    return (a.count or 1) * (2 * DOWN * tempo(a) + hold) + 0.2 * ((a.count or 1) - 1)


def _squat_resolve(a: Action, duration: float) -> Action:
    return replace(a, end=a.start + duration, count=a.count or 1)


def _squat_apply(a: Action, buf: PoseBuffer, ctx: Context, shape: str) -> None:
    depth, back, pelvis_pitch, trunk_pitch, _, arms_forward = SQUATS[_shape(a, shape)]
    n = a.count or 1
    period = a.duration / n
    down = min(DOWN * tempo(a), 0.4 * period)
    size = float(np.clip(a.scale, 0.5, 1.3)) * ctx.jitter(a, 0.04)
    times, values = [a.start], [0.0]
    for j in range(n):
        t0 = a.start + j * period
        times += [t0 + down, t0 + period - down - 0.05 * (j < n - 1), t0 + period - 0.02]
        values += [1.0, 1.0, 0.0]
    w = keys(buf.t, times, values)
    buf.add_pelvis(w, dz=-depth * size, dx=-back * size, pitch=pelvis_pitch * size)
    buf.add_trunk(w, pitch=trunk_pitch)
    if arms_forward:
        arms = named("forward", LEFT), named("forward", RIGHT)
        for side in (LEFT, RIGHT):
            buf.blend_arm(side, 0.75 * w, *arms[side])


def _rise_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    """Stand up from a squat, a seat or the knees: the body is down from the start of the motion."""
    depth, back, pelvis_pitch, trunk_pitch, _, _ = SQUATS[_shape(a, "sit")]
    rise_t = a.start + 0.25 * a.duration
    w = 1.0 - keys(buf.t, [rise_t, a.end - 0.1], [0.0, 1.0])
    w[buf.t > a.end] = 0.0
    buf.add_pelvis(w, dz=-depth, dx=-back, pitch=pelvis_pitch)
    buf.add_trunk(w, pitch=trunk_pitch + 15.0)


BOW_NECK = 3.0  # [deg] the head follows the trunk in a bow, barely bent on the neck


def _bow_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    span = a.duration
    size = float(np.clip(a.scale, 0.5, 1.5)) * ctx.jitter(a, 0.05)
    total = 48.0 * size if a.angle is None else float(np.clip(a.angle, 10.0, 90.0))
    w = envelope(buf.t, a.start, a.end, 0.36 * span, 0.36 * span)
    buf.add_pelvis(w, pitch=0.45 * total, dx=-0.07 * total / 48.0)
    buf.add_trunk(w, pitch=0.55 * total)
    buf.neck[:, 1] += np.deg2rad(BOW_NECK) * w


def _bend_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    span = a.duration
    w = envelope(buf.t, a.start, a.end, 0.35 * span, 0.33 * span)
    direction = a.direction or "forward"
    size = float(np.clip(a.scale, 0.5, 1.4))
    if direction in ("left", "right"):
        buf.add_trunk(w, roll=(-28.0 if direction == "left" else 28.0) * size)
        buf.add_pelvis(w, dy=(-0.04 if direction == "left" else 0.04))
        return
    if direction == "backward":
        buf.add_trunk(w, pitch=-20.0 * size)
        buf.add_pelvis(w, dx=0.05, pitch=-5.0)
        return
    buf.add_pelvis(w, pitch=40.0 * size, dx=-0.1 * size, dz=-0.02)
    buf.add_trunk(w, pitch=40.0 * size)
    for side in (LEFT, RIGHT):
        buf.arm_hang[side] = np.maximum(buf.arm_hang[side], w)


def _lean_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    span = a.duration
    w = envelope(buf.t, a.start, a.end, 0.35 * span, 0.33 * span)
    size = float(np.clip(a.scale, 0.5, 1.5))
    table = {"forward": (0.0, 22.0), "backward": (0.0, -15.0), "left": (-16.0, 0.0), "right": (16.0, 0.0)}
    roll, pitch = table.get(a.direction or "forward", table["forward"])
    buf.add_trunk(w, roll=roll * size, pitch=pitch * size)
    buf.add_pelvis(w, dx=-0.03 * np.sign(pitch), dy=0.03 * np.sign(roll), roll=0.3 * roll * size)


def _twist_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    n = a.count or (1 if a.direction in ("left", "right") else 2)
    span = a.duration
    first = -1.0 if a.direction == "right" else 1.0
    amp = 40.0 * float(np.clip(a.scale, 0.5, 1.4))
    times, values = [a.start], [0.0]
    for j in range(n):
        times.append(a.start + (j + 0.5) * span / (n + 0.5))
        values.append(amp * first * (1 if j % 2 == 0 else -1))
    times.append(a.end)
    values.append(0.0)
    buf.spine[:, 2] += np.deg2rad(keys(buf.t, times, values))
    buf.pelvis_ang[:, 2] += 0.25 * np.deg2rad(keys(buf.t, times, values))


def _sway_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    w = envelope(buf.t, a.start, a.end, 0.5)
    period = 2.0 * tempo(a)
    phase = np.sin(2 * np.pi * (buf.t - a.start) / period)
    amp = float(np.clip(a.scale, 0.5, 1.5))
    buf.pelvis_shift[:, 1] += w * amp * 0.06 * phase
    buf.spine[:, 0] += w * amp * np.deg2rad(6.0) * phase
    buf.pelvis_ang[:, 0] -= w * amp * np.deg2rad(3.0) * phase


def _stand_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    """Standing still: the idle motion already present is all there is."""


def _balance_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    """Arms out to keep balance (with a slight sway)."""
    for side in (LEFT, RIGHT):
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, named("side", side), 0.6, 0.5))
    w = envelope(buf.t, a.start, a.end, 0.5)
    buf.spine[:, 0] += w * np.deg2rad(4.0) * np.sin(2 * np.pi * 0.7 * (buf.t - a.start))


def _span(seconds: float, hold: float = 0.0):
    return lambda a: seconds * tempo(a) + (a.hold if a.hold is not None else hold)


def going_down(shape: str, flexible: bool = True, min_duration: float = 1.2) -> Behaviour:
    """Going down into a squat, a seat, the knees or a crouch (``shape``, a key of ``SQUATS``) and up again."""
    return Behaviour(
        natural=lambda a: _squat_natural(a, shape),
        apply=lambda a, buf, ctx: _squat_apply(a, buf, ctx, shape),
        resolve=_squat_resolve,
        flexible=(lambda a: a.hold is None) if flexible else (lambda a: False),
        min_duration=min_duration,
    )


SQUAT = going_down("squat", flexible=False, min_duration=1.0)
SIT = going_down("sit")
KNEEL = going_down("kneel")
CROUCH = going_down("crouch", min_duration=1.0)
RISE = Behaviour(lambda a: 2.2 * tempo(a), _rise_apply, min_duration=1.0)
BOW = Behaviour(_span(1.8, 0.7), _bow_apply, flexible=lambda a: a.hold is None, min_duration=1.0)
BEND = Behaviour(_span(1.8, 0.8), _bend_apply, flexible=lambda a: a.hold is None, min_duration=1.0)
LEAN = Behaviour(_span(1.4, 1.0), _lean_apply, flexible=lambda a: a.hold is None, min_duration=0.8)
TWIST = Behaviour(lambda a: (a.count or 2) * 1.0 * tempo(a) + 0.6, _twist_apply, min_duration=0.8)
SWAY = Behaviour(lambda a: 4.0 * tempo(a), _sway_apply, flexible=lambda a: True, min_duration=1.0)
STAND = Behaviour(
    lambda a: a.hold if a.hold is not None else 2.0, _stand_apply, flexible=lambda a: True, min_duration=0.3
)
IDLE = Behaviour(lambda a: 4.0, _stand_apply, flexible=lambda a: True, min_duration=0.3)
BALANCE = Behaviour(_span(0.0, 3.0), _balance_apply, flexible=lambda a: True, min_duration=1.0)
