"""Forceful arm actions with a wind-up: punch, push, pull, throw, catch, and club or racket swings."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harmon.geometry import unit
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.arm_poses import mirror
from harmon.motion.generators.composer.synth.armkit import fit_count, gesture, limbs, named, tempo
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.reach import reach
from harmon.motion.generators.composer.synth.timing import envelope, keys

PUNCH_PERIOD = 0.7  # [s]


def _pt(buf: PoseBuffer, side: int, xyz) -> np.ndarray:
    return mirror(np.asarray(xyz, float), side) * buf.body.height / 1.72


# --- punch ---------------------------------------------------------------------------------------


def _punch_natural(a: Action) -> float:
    n = a.count or (4 if a.style == "boxing" else 1)
    return (0.9 + n * PUNCH_PERIOD) * tempo(a)


def _punch_resolve(a: Action, duration: float) -> Action:
    least = 4 if a.style == "boxing" else 1
    n, _ = fit_count(duration, 0.9 * tempo(a), PUNCH_PERIOD * tempo(a), a.count, least)
    return replace(a, end=a.start + duration, count=n)


def _strike_direction(direction: str | None, side: int) -> np.ndarray:
    if direction == "across":  # toward the other side: a hook
        direction = "left" if side == 1 else "right"
    table = {
        "up": (0.6, -0.05, 0.8),
        "left": (0.55, 0.55, 0.1) if side == 1 else (0.3, 0.95, 0.1),
        "right": (0.55, -0.55, 0.1) if side == 0 else (0.3, -0.95, 0.1),
        "down": (0.8, -0.05, -0.55),
    }
    d = table.get(direction or "forward", (1.0, -0.06, 0.05))
    return unit(d) if direction in ("left", "right") else mirror(unit(d), side)


def _punch_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    rise, fall = 0.45 * k, 0.45 * k
    both = a.side == "both" or a.style == "boxing"
    n, period = fit_count(a.duration, rise + fall, PUNCH_PERIOD * k, a.count, 4 if a.style == "boxing" else 1)
    arms = (1, 0) if both else limbs(a)
    guard_pose = {
        s: reach(buf.body, s, _pt(buf, s, (0.2, 0.1, 0.13)), mirror(np.array([0.0, 0.5, -1.0]), s)) for s in (0, 1)
    }
    strikes: dict[int, list[tuple[float, tuple]]] = {s: [(a.start + rise, guard_pose[s])] for s in arms}
    twist_t, twist_v = [a.start, a.start + rise], [0.0, 0.0]
    for j in range(n):
        side = arms[j % len(arms)]
        t0 = a.start + rise + j * period
        d = _strike_direction(a.direction, side)
        hit = named("hook", side) if a.style == "hook" else (d, d)  # a hook lands with the elbow bent
        strikes[side] += [
            (t0 + 0.1 * period, guard_pose[side]),
            (t0 + 0.38 * period, hit),
            (t0 + 0.55 * period, hit),
        ]
        strikes[side] += [(t0 + 0.95 * period, guard_pose[side])]
        sign = 1.0 if side == 1 else -1.0  # a right punch turns the chest to the left
        twist_t += [t0 + 0.38 * period, t0 + 0.95 * period]
        twist_v += [18.0 * sign, 0.0]
    twist_t.append(a.end)
    twist_v.append(0.0)
    for side in arms:
        gesture(buf, side, a.start, a.end, strikes[side])
    buf.spine[:, 2] += np.deg2rad(keys(buf.t, twist_t, twist_v))
    buf.add_trunk(envelope(buf.t, a.start, a.end, rise, fall), pitch=6.0)


# --- push / pull / catch -------------------------------------------------------------------------


def _push_apply(a: Action, buf: PoseBuffer, ctx: Context, pull: bool) -> None:
    """Both hands push away from the chest, or (``pull``) reach out and draw back."""
    push = not pull
    span = a.duration
    near = {
        s: reach(buf.body, s, _pt(buf, s, (0.17, 0.16, 0.0)), mirror(np.array([-0.2, 0.6, -1.0]), s)) for s in (0, 1)
    }
    far = {s: (mirror(unit((1.0, 0.1, -0.06)), s),) * 2 for s in (0, 1)}
    first, second = (far, near) if pull else (near, far)
    t1, t2, t3 = a.start + 0.25 * span, a.start + 0.5 * span, a.start + 0.72 * span
    for side in limbs(a, "both"):
        gesture(buf, side, a.start, a.end, [(t1, first[side]), (t2, second[side]), (t3, second[side])])
    lean = 12.0 if push else -8.0
    w = keys(
        buf.t,
        [a.start, t1, t2, t3, a.end],
        [0.0, 0.0 if push else 1.0, 1.0 if push else 0.0, 0.5, 0.0],
    )
    buf.add_trunk(w, pitch=lean)
    buf.add_pelvis(w, dx=0.05 if push else -0.04)


def _catch_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    span = a.duration
    out = {
        s: reach(buf.body, s, _pt(buf, s, (0.45, 0.12, 0.08)), mirror(np.array([0.0, 1.0, -0.6]), s)) for s in (0, 1)
    }
    held = {
        s: reach(buf.body, s, _pt(buf, s, (0.28, 0.07, -0.02)), mirror(np.array([0.0, 1.0, -0.8]), s)) for s in (0, 1)
    }
    for side in limbs(a, "both"):
        gesture(
            buf,
            side,
            a.start,
            a.end,
            [
                (a.start + 0.3 * span, out[side]),
                (a.start + 0.5 * span, held[side]),
                (a.start + 0.75 * span, held[side]),
            ],
        )


# --- throw ---------------------------------------------------------------------------------------


def _throw_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    span = a.duration
    side = limbs(a)[0]
    other = 1 - side
    sign = 1.0 if side == 1 else -1.0  # +1: right-handed throw
    t_wind, t_release, t_follow = a.start + 0.35 * span, a.start + 0.55 * span, a.start + 0.7 * span
    if a.style == "underhand" or a.direction == "down":
        wind = (mirror(unit((-0.6, 0.2, -0.75)), side), mirror(unit((-0.55, 0.2, -0.8)), side))
        release = (mirror(unit((0.8, 0.05, -0.2)), side), mirror(unit((0.85, 0.0, 0.3)), side))
        follow = release
    else:
        wind = (mirror(unit((-0.45, 0.6, 0.55)), side), mirror(unit((-0.35, 0.15, 0.92)), side))
        release = (mirror(unit((0.75, 0.25, 0.6)), side), mirror(unit((0.9, 0.1, 0.42)), side))
        follow = (mirror(unit((0.6, -0.35, -0.7)), side), mirror(unit((0.6, -0.5, -0.6)), side))
    gesture(buf, side, a.start, a.end, [(t_wind, wind), (t_release, release), (t_follow, follow)])
    aim = (mirror(unit((0.85, 0.3, 0.3)), other), mirror(unit((0.9, 0.1, 0.35)), other))
    tuck = (mirror(unit((0.2, 0.3, -0.95)), other), mirror(unit((0.8, -0.4, -0.2)), other))
    gesture(buf, other, a.start, a.end, [(t_wind, aim), (t_follow, tuck)])
    times = [a.start, t_wind, t_release, t_follow, a.end]
    buf.spine[:, 2] += np.deg2rad(keys(buf.t, times, [0.0, -28.0 * sign, 10.0 * sign, 22.0 * sign, 0.0]))
    buf.spine[:, 1] += np.deg2rad(keys(buf.t, times, [0.0, -8.0, 10.0, 18.0, 0.0]))
    buf.pelvis_shift[:, 0] += keys(buf.t, times, [0.0, -0.05, 0.04, 0.06, 0.0])
    buf.pelvis_ang[:, 2] += np.deg2rad(keys(buf.t, times, [0.0, -10.0 * sign, 6.0 * sign, 10.0 * sign, 0.0]))


# --- swing (golf club, racket, bat) ---------------------------------------------------------------


def _swing_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    span = a.duration
    style = a.style or "golf"
    t_addr, t_back, t_hit, t_follow = (a.start + f * span for f in (0.2, 0.45, 0.58, 0.72))
    times = [a.start, t_addr, t_back, t_hit, t_follow, a.end]
    if style == "golf":
        grip = [(0.32, 0.0, -0.38), (0.08, -0.42, 0.12), (0.32, 0.0, -0.38), (0.1, 0.42, 0.14)]
        for side in (0, 1):
            pole = mirror(np.array([0.0, 0.4, -1.0]), side)
            key_list = []
            for tk, g in zip(times[1:5], grip, strict=True):
                target = np.array(g) * buf.body.height / 1.72 + np.array([0.0, 0.035 if side == 0 else -0.035, 0.0])
                key_list.append((tk, reach(buf.body, side, target, pole)))
            gesture(buf, side, a.start, a.end, key_list)
        buf.spine[:, 2] += np.deg2rad(keys(buf.t, times, [0.0, 0.0, -55.0, 0.0, 60.0, 0.0]))
        w = envelope(buf.t, a.start, a.end, 0.2 * span)
        buf.add_trunk(w, pitch=22.0)
        buf.add_pelvis(w, dz=-0.05, dx=-0.05, pitch=18.0)
        return
    side = limbs(a)[0]
    sign = 1.0 if side == 1 else -1.0
    back = (mirror(unit((-0.5, 0.85, 0.1)), side), mirror(unit((-0.6, 0.6, 0.3)), side))
    hit = (mirror(unit((0.6, 0.7, 0.05)), side), mirror(unit((0.95, 0.1, 0.1)), side))
    follow = (mirror(unit((0.7, -0.5, 0.4)), side), mirror(unit((0.3, -0.9, 0.3)), side))
    gesture(buf, side, a.start, a.end, [(t_addr, back), (t_back, back), (t_hit, hit), (t_follow, follow)])
    buf.spine[:, 2] += np.deg2rad(keys(buf.t, times, [0.0, -30.0 * sign, -35.0 * sign, 0.0, 35.0 * sign, 0.0]))
    buf.add_pelvis(envelope(buf.t, a.start, a.end, 0.2 * span), dz=-0.04)


def _span(seconds: float):
    return lambda a: seconds * tempo(a)


PUNCH = Behaviour(_punch_natural, _punch_apply, _punch_resolve, lambda a: a.count is None and a.style == "boxing", 0.8)
PUSH = Behaviour(_span(2.2), lambda a, buf, ctx: _push_apply(a, buf, ctx, pull=False), min_duration=1.0)
PULL = Behaviour(_span(2.2), lambda a, buf, ctx: _push_apply(a, buf, ctx, pull=True), min_duration=1.0)
CATCH = Behaviour(_span(2.0), _catch_apply, min_duration=1.0)
THROW = Behaviour(_span(2.2), _throw_apply, min_duration=1.0)
SWING = Behaviour(_span(2.8), _swing_apply, min_duration=1.2)
