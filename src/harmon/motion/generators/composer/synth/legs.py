"""Leg actions from a planted stance: kicks, lifting a knee or leg (standing on one leg), lunges,
stepping or marching on the spot and stomping. The weight shifts over the standing foot first."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.armkit import gesture, hold_keys, named, tempo
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import LEFT, RIGHT, PoseBuffer
from harmon.motion.generators.composer.synth.feet import FootMove
from harmon.motion.generators.composer.synth.gait import GAITS, StepWindow
from harmon.motion.generators.composer.synth.timing import envelope, keys

KICK_TIME = 1.3  # [s] one kick, weight shift to recovery
SHIFT = 0.075  # [m] pelvis over the standing foot
# ankle keys (fraction of the foot's flight, heading-frame offset from the planted ankle [m], toe pitch [deg]);
# y is outward (mirrored for the right leg)
KICK_PATHS = {
    "forward": (
        (0.2, (-0.12, 0.0, 0.1), 20),
        (0.42, (0.25, 0.0, 0.3), 25),
        (0.58, (0.64, 0.0, 0.43), 40),
        (0.75, (0.3, 0.0, 0.3), 25),
        (0.9, (0.05, 0.0, 0.06), 5),
    ),
    "side": ((0.25, (0.08, 0.08, 0.18), 10), (0.55, (0.1, 0.5, 0.42), 20), (0.8, (0.05, 0.12, 0.12), 5)),
    "backward": ((0.3, (0.15, 0.0, 0.2), 10), (0.58, (-0.52, 0.0, 0.36), 30), (0.85, (-0.06, 0.0, 0.06), 5)),
}
LIFT_POSES = {  # held foot offset for each way of lifting a leg [m]
    "knee": (0.3, 0.0, 0.36),
    "leg": (0.5, 0.0, 0.3),
    "side": (0.02, 0.42, 0.22),
    "back": (-0.3, 0.0, 0.3),
    "one_leg": (0.12, 0.0, 0.22),
}


def _side(a: Action, default: int = RIGHT) -> int:
    return {"left": LEFT, "right": RIGHT}.get(a.side or "", default)


def _world(buf: PoseBuffer, time: float, anchor: np.ndarray, offset, side: int) -> np.ndarray:
    """World point ``offset`` (heading frame, y outward for ``side``) from a planted ``anchor``."""
    _, yaw = buf.root_at(time)
    x, y, z = offset
    y = y if side == LEFT else -y
    c, s = np.cos(yaw), np.sin(yaw)
    return anchor + np.array([c * x - s * y, s * x + c * y, z])


def _shift(buf: PoseBuffer, times, weights, stance: int, amount: float = SHIFT) -> None:
    w = keys(buf.t, times, weights)
    buf.pelvis_shift[:, 1] += w * (amount if stance == LEFT else -amount)


def _lift(buf: PoseBuffer, side: int, t0: float, t1: float, path, scale: float = 1.0, up_scale: float = 1.0) -> bool:
    plan = buf.feet[side]
    anchor, yaw = plan.placement(t0)
    pts = tuple(
        (u, tuple(_world(buf, t0, anchor, (o[0] * scale, o[1] * scale, o[2] * up_scale), side)), np.deg2rad(p))
        for u, o, p in path
    )
    return plan.add(FootMove(t0=t0, t1=t1, start=anchor, end=anchor, yaw0=yaw, yaw1=yaw, path=pts))


# --- kick ---------------------------------------------------------------------------------------------


def _kick_natural(a: Action) -> float:
    return (a.count or 1) * KICK_TIME * tempo(a) + 0.2


def _kick_resolve(a: Action, duration: float) -> Action:
    return replace(a, end=a.start + duration, count=a.count or 1)


def _kick_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    n = a.count or 1
    period = (a.duration - 0.1) / n
    direction = a.direction if a.direction in KICK_PATHS else "forward"
    size = float(np.clip(a.scale, 0.6, 1.25)) * ctx.jitter(a, 0.04)
    for j in range(n):
        side = (RIGHT if j % 2 == 0 else LEFT) if a.side == "both" else _side(a)
        stance = 1 - side
        t0 = a.start + j * period
        fly0, fly1 = t0 + 0.25 * period, t0 + 0.88 * period
        _shift(buf, [t0, fly0, fly1, t0 + period], [0.0, 1.0, 1.0, 0.0], stance)
        if not _lift(buf, side, fly0, fly1, KICK_PATHS[direction], size, size):
            continue
        peak = fly0 + 0.58 * (fly1 - fly0)
        w = keys(buf.t, [fly0, peak, fly1], [0.0, 1.0, 0.0])
        if direction == "forward":
            buf.add_trunk(w, pitch=-10.0)
            buf.add_pelvis(w, pitch=-8.0)
        elif direction == "side":
            buf.add_trunk(w, roll=18.0 if side == LEFT else -18.0)
        else:
            buf.add_trunk(w, pitch=25.0)
        for arm in (LEFT, RIGHT):
            guard = named("forward_down", arm) if arm == side else named("diagonal_up", arm)
            gesture(buf, arm, t0, t0 + period, hold_keys(t0, t0 + period, guard, 0.35 * period, 0.25 * period))


# --- lifting a knee or a leg, standing on one leg --------------------------------------------------------------


def _lift_natural(a: Action) -> float:
    return 1.6 * tempo(a) + (a.hold if a.hold is not None else 1.8)


def _lift_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    side = _side(a, LEFT if a.style == "one_leg" else RIGHT)
    stance = 1 - side
    style = a.style if a.style in LIFT_POSES else "knee"
    t_up, t_down = a.start + 0.4, a.end - 0.3
    _shift(buf, [a.start, t_up, t_down, a.end], [0.0, 1.0, 1.0, 0.0], stance, SHIFT * 1.1)
    fly0, fly1 = a.start + 0.3, a.end - 0.35
    ua = min(0.4, 0.5 / max(fly1 - fly0, 1e-3))
    pose = LIFT_POSES[style]
    _lift(buf, side, fly0, fly1, ((ua, pose, 20), (1.0 - ua, pose, 20)), float(np.clip(a.scale, 0.6, 1.3)))
    if style in ("one_leg", "side", "leg", "back") or a.target == "balance":
        for arm in (LEFT, RIGHT):
            gesture(buf, arm, a.start, a.end, hold_keys(a.start, a.end, named("side", arm), 0.6, 0.5))
    w = envelope(buf.t, t_up, t_down, 0.3)
    if style == "back":
        buf.add_trunk(w, pitch=10.0)
    elif style == "leg":
        buf.add_trunk(w, pitch=-6.0)


# --- lunge -------------------------------------------------------------------------------------------------------


def _lunge_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    side = _side(a)
    span = a.duration
    direction = a.direction or "forward"
    size = float(np.clip(a.scale, 0.6, 1.3))
    out = {
        "forward": (0.75, 0.0, 0.0),
        "backward": (-0.7, 0.0, 0.0),
        "left": (0.05, 0.55, 0.0),
        "right": (0.05, 0.55, 0.0),
        "side": (0.05, 0.55, 0.0),
    }
    if direction in ("left", "right"):
        side = LEFT if direction == "left" else RIGHT
    o = np.array(out.get(direction, out["forward"])) * size
    plan = buf.feet[side]
    anchor, yaw = plan.placement(a.start)
    target = _world(buf, a.start, anchor, o, side)
    t1, t2, t3, t4 = (a.start + f * span for f in (0.05, 0.3, 0.7, 0.95))
    lift = 0.06
    plan.add(FootMove(t1, t2, anchor, target, yaw, yaw, lift=lift))
    plan.add(FootMove(t3, t4, target, anchor, yaw, yaw, lift=lift))
    w = keys(buf.t, [a.start, t2, 0.5 * (t2 + t3), t3, a.end], [0.0, 0.35, 1.0, 0.35, 0.0])
    sign = 1.0 if side == LEFT else -1.0
    buf.add_pelvis(w, dz=-0.27 * size, dx=0.45 * o[0], dy=0.5 * o[1] * sign)
    if a.style == "fencing":
        gesture(buf, RIGHT, a.start, a.end, hold_keys(a.start, a.end, named("forward", RIGHT), 0.3 * span, 0.25 * span))


# --- stepping on the spot, stomping ----------------------------------------------------------------------------------


def _in_place_natural(a: Action) -> float:
    return (a.count or 6) * 0.55 * tempo(a) + 0.4


def _in_place_resolve(a: Action, duration: float) -> Action:
    n = a.count or max(2, int((duration - 0.4) / (0.55 * tempo(a))))
    return replace(a, end=a.start + duration, count=n)


def _in_place_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    n = a.count or 6
    period = (a.duration - 0.4) / n
    high = {"march": 0.24, "jog": 0.18, "knee": 0.34}.get(a.style or "", 0.12)
    window = StepWindow(a.start, a.end - 0.2, GAITS["march" if a.style == "march" else "walk"], 1.0)
    first = _side(a, int(ctx.rng(a).integers(2)))
    for j in range(n):
        side = first if j % 2 == 0 else 1 - first
        t0 = a.start + 0.2 + j * period
        t1 = t0 + 0.8 * period
        if _lift(buf, side, t0, t1, ((0.5, (0.08 if high > 0.2 else 0.03, 0.0, high), 10),)):
            window.landings.append((t1, side))
        stance = 1 - side
        _shift(buf, [t0 - 0.1 * period, t0 + 0.3 * period, t1, t1 + 0.15 * period], [0.0, 0.6, 0.6, 0.0], stance, 0.04)
    ctx.windows.append(window)


def _stomp_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    n = a.count or 1
    period = (a.duration - 0.2) / n
    for j in range(n):
        side = _side(a) if a.side in ("left", "right") else (RIGHT if j % 2 == 0 else LEFT)
        t0 = a.start + 0.1 + j * period
        _shift(buf, [t0, t0 + 0.3 * period, t0 + 0.8 * period, t0 + period], [0.0, 1.0, 1.0, 0.0], 1 - side, 0.06)
        _lift(buf, side, t0 + 0.2 * period, t0 + 0.8 * period, ((0.7, (0.1, 0.0, 0.28), 5),))
        w = keys(buf.t, [t0 + 0.75 * period, t0 + 0.85 * period, t0 + period], [0.0, 1.0, 0.0])
        buf.pelvis_dz -= 0.05 * w


KICK = Behaviour(_kick_natural, _kick_apply, _kick_resolve, min_duration=0.9)
LIFT_LEG = Behaviour(_lift_natural, _lift_apply, flexible=lambda a: a.hold is None, min_duration=1.2)
LUNGE = Behaviour(lambda a: 2.8 * tempo(a), _lunge_apply, min_duration=1.4)
STEP_IN_PLACE = Behaviour(_in_place_natural, _in_place_apply, _in_place_resolve, lambda a: a.count is None, 1.0)
STOMP = Behaviour(lambda a: (a.count or 1) * 1.0 + 0.2, _stomp_apply, min_duration=0.8)
