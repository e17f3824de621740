"""Communicative arm gestures: wave, raise, lower, point, clap, salute, reach, show a hand, spread, cheer."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harmon.geometry import unit
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.arm_poses import mirror
from harmon.motion.generators.composer.synth.armkit import (
    fit_count,
    gesture,
    hold_keys,
    limbs,
    named,
    rotate_about,
    tempo,
)
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.reach import reach, reach_landmark
from harmon.motion.generators.composer.synth.timing import envelope

WAVE_PERIOD = 0.7  # [s] one side-to-side cycle of the hand
CLAP_PERIOD = 0.5  # [s]
HOLD = 1.6  # [s] default hold of a held pose


def _held(a: Action, rise: float = 0.75, fall: float = 0.7) -> float:
    return (rise + fall) * tempo(a) + (a.hold if a.hold is not None else HOLD)


def _resolve_hold(a: Action, duration: float) -> Action:
    return replace(a, end=a.start + duration)


def _holdable(a: Action) -> bool:
    return a.hold is None


# --- wave -------------------------------------------------------------------------------------


def _wave_natural(a: Action) -> float:
    return (1.05 + (a.count or 3) * WAVE_PERIOD) * tempo(a)


def _wave_resolve(a: Action, duration: float) -> Action:
    n, _ = fit_count(duration, 1.05 * tempo(a), WAVE_PERIOD * tempo(a), a.count, least=2)
    return replace(a, end=a.start + duration, count=n)


def _wave_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    rise, fall = 0.55 * k, 0.5 * k
    n, period = fit_count(a.duration, rise + fall, WAVE_PERIOD * k, a.count, least=2)
    amp = np.deg2rad(28.0) * float(np.clip(a.scale, 0.6, 1.4)) * ctx.jitter(a)
    for side in limbs(a):
        sign = 1.0 if side == 0 else -1.0
        upper = mirror(unit((0.3, 0.93, 0.12)), side)
        up = mirror(unit((0.12, 0.12, 1.0)), side)
        keys = []
        for j in range(2 * n + 1):
            angle = amp * (1.0 if j % 2 else -1.0) * sign  # + rotates the forearm inward
            u, f = rotate_about((upper, up), np.array([1.0, 0.0, 0.0]), 0.15 * angle)
            _, f = rotate_about((u, up), np.array([1.0, 0.0, 0.0]), angle)
            keys.append((a.start + rise + j * period / 2.0, (u, f)))
        gesture(buf, side, a.start, a.end, keys)


# --- raise / lower / spread / cheer -------------------------------------------------------------

_RAISE_POSE = {
    "up": "up",
    "forward": "forward",
    "side": "side",
    "left": "side",
    "right": "side",
    "down": "forward_down",
}


def _raise_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    for side in limbs(a):
        name = _RAISE_POSE.get(a.direction or "up", "up")
        if a.direction in ("left", "right") and a.side == "both":
            name = "side"
        pose = named(name, side)
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, 0.8 * k, 0.75 * k))


def _spread_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    for side in limbs(a, "both"):
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, named("side", side), 0.8 * k, 0.75 * k))


def _cheer_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    span = a.duration
    for side in limbs(a, "both"):
        up = named("up", side)
        keys = [(a.start + 0.6 * k, up)]
        n = max(1, int((span - 1.2 * k) / 0.45))
        for j in range(n):
            tilt = np.deg2rad(14.0) * (1 if j % 2 == 0 else 0)
            keys.append(
                (
                    a.start + 0.6 * k + (j + 0.5) * (span - 1.2 * k) / n,
                    rotate_about(up, np.array([0.0, 1.0, 0.0]), tilt),
                )
            )
        keys.append((a.end - 0.6 * k, up))
        gesture(buf, side, a.start, a.end, keys)


def _lower_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    """Arms go back to rest: the rest pose is what every gesture returns to, so nothing to add."""


# --- point / reach / show ----------------------------------------------------------------------


def point_direction(direction: str | None, side: int) -> np.ndarray:
    """Chest-frame unit direction an arm of ``side`` points in for a plan direction."""
    same = "left" if side == 0 else "right"
    if direction in ("left", "right"):
        d = (0.15, 1.0, 0.12) if direction == same else (0.7, -0.72, 0.15)
        return mirror(unit(d), side)
    table = {
        "up": (0.35, 0.2, 1.0),
        "down": (0.75, 0.12, -0.7),
        "backward": (-0.65, 0.55, 0.1),
        "side": (0.15, 1.0, 0.12),
    }
    return mirror(unit(table.get(direction or "forward", (1.0, 0.06, 0.12))), side)


def _point_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    for side in limbs(a):
        d = point_direction(a.direction, side)
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, (d, d), 0.7 * k, 0.6 * k))


def _reach_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    direction = a.direction or "forward"
    w = envelope(buf.t, a.start, a.end, 0.8 * k, 0.7 * k)
    if direction == "down":
        buf.add_pelvis(w, dz=-0.12, dx=-0.06, pitch=25.0)
        buf.add_trunk(w, pitch=25.0)
        for side in limbs(a):
            buf.arm_hang[side] = np.maximum(buf.arm_hang[side], w)
        return
    if direction == "forward":
        buf.add_trunk(w, pitch=10.0)
        buf.collar += 0.5 * np.deg2rad(8.0) * w[None]
    if direction == "up":
        buf.add_trunk(w, pitch=-5.0)
    for side in limbs(a):
        d = point_direction(direction, side) if direction != "forward" else mirror(unit((1.0, 0.1, -0.08)), side)
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, (d, d), 0.8 * k, 0.7 * k))


def _show_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    """Bring a hand up in front of the chest so a finger gesture can be seen."""
    k = tempo(a)
    for side in limbs(a):
        target = mirror(np.array([0.3, 0.17, 0.07]), side) * buf.body.height / 1.72
        pose = reach(buf.body, side, target, mirror(np.array([0.0, 0.6, -1.0]), side))
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, 0.7 * k, 0.6 * k))


def _high_five_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    for side in limbs(a):
        pose = (mirror(unit((0.45, 0.25, 0.85)), side), mirror(unit((0.3, 0.15, 0.95)), side))
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, 0.6 * k, 0.6 * k))


# --- clap / salute -----------------------------------------------------------------------------


def _clap_natural(a: Action) -> float:
    return (1.0 + (a.count or 4) * CLAP_PERIOD) * tempo(a)


def _clap_resolve(a: Action, duration: float) -> Action:
    n, _ = fit_count(duration, 1.0 * tempo(a), CLAP_PERIOD * tempo(a), a.count, least=3)
    return replace(a, end=a.start + duration, count=n)


def _clap_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    rise, fall = 0.5 * k, 0.5 * k
    n, period = fit_count(a.duration, rise + fall, CLAP_PERIOD * k, a.count, least=3)
    s = buf.body.height / 1.72
    height = 0.02 if (a.direction or "") != "up" else 0.45
    for side in (0, 1):
        pole = mirror(np.array([0.0, 1.0, -0.8]), side)
        opened = reach(buf.body, side, mirror(np.array([0.3, 0.21, height + 0.02]), side) * s, pole)
        closed = reach(buf.body, side, mirror(np.array([0.34, 0.012, height]), side) * s, pole)
        keys = [(a.start + rise, opened)]
        for j in range(n):
            t0 = a.start + rise + j * period
            keys += [(t0 + 0.5 * period, closed), (t0 + period, opened)]
        gesture(buf, side, a.start, a.end, keys)


def _salute_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    for side in limbs(a):
        pose = reach_landmark(buf.body, side, "forehead", mirror(np.array([-0.01, 0.03, 0.0]), side))
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, 0.6 * k, 0.6 * k))


def _fixed(seconds: float):
    return lambda a: seconds * tempo(a)


WAVE = Behaviour(_wave_natural, _wave_apply, _wave_resolve, lambda a: a.count is None, 1.2)
RAISE = Behaviour(_held, _raise_apply, _resolve_hold, _holdable, 1.0)
SPREAD = Behaviour(_held, _spread_apply, _resolve_hold, _holdable, 1.0)
CHEER = Behaviour(lambda a: 3.0 * tempo(a), _cheer_apply, _resolve_hold, _holdable, 1.5)
LOWER = Behaviour(_fixed(0.8), _lower_apply, min_duration=0.2)
POINT = Behaviour(_held, _point_apply, _resolve_hold, _holdable, 1.0)
REACH = Behaviour(_held, _reach_apply, _resolve_hold, _holdable, 1.0)
SHOW_HAND = Behaviour(lambda a: _held(a, 0.7, 0.6) + 0.4, _show_apply, _resolve_hold, _holdable, 1.2)
HIGH_FIVE = Behaviour(_fixed(2.0), _high_five_apply, min_duration=1.0)
CLAP = Behaviour(_clap_natural, _clap_apply, _clap_resolve, lambda a: a.count is None, 1.2)
SALUTE = Behaviour(lambda a: _held(a, 0.6, 0.6) - 0.3, _salute_apply, _resolve_hold, _holdable, 1.0)
