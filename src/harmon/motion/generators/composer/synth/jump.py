"""Jumps: a crouch (anticipation), push-off with the arms swinging up, a ballistic flight, a landing
that absorbs into the knees. In place, forward/backward/sideways, turning in the air, hops on one
leg and jumping jacks."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.armkit import gesture, named
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import LEFT, RIGHT, PoseBuffer
from harmon.motion.generators.composer.synth.feet import FootMove
from harmon.motion.generators.composer.synth.gait import home
from harmon.motion.generators.composer.synth.locomotion import HEADING
from harmon.motion.generators.composer.synth.timing import keys, minjerk

GRAVITY = 9.81  # [m/s^2]
PREP = 0.35  # [s] crouch before the first jump
CYCLE = 0.95  # [s] from one take-off crouch to the next
SETTLE = 0.5  # [s] after the last landing
CROUCH = 0.15  # [m]
TAKEOFF_RISE = 0.04  # [m] pelvis above standing at take-off (legs straight, heels up)
LANDING_DEPTH = 0.1  # [m] pelvis below standing where a landing has absorbed the fall
PUSH_SHARE = 0.3  # longest push-off, as a share of a jump's cycle
DEFAULT_DISTANCE = {"forward": 0.6, "backward": 0.35, "left": 0.35, "right": 0.35}


JACKS = 2  # jumping jacks when not counted
FLIGHT = 0.36  # share of a jump's cycle in the air (a flight well under the retargeter's longest)
JACK_FLIGHT = 0.28  # share of a jumping jack's cycle in the air


def _count(a: Action) -> int:
    """Take-offs: a jumping jack is two (out to the wide stance, arms up; back in, arms down)."""
    if a.style == "jack":
        return 2 * (int(a.count) if a.count else JACKS)
    return int(a.count) if a.count else 1


def _natural(a: Action) -> float:
    return (PREP + _count(a) * CYCLE + SETTLE) / float(np.clip(a.speed, 0.6, 1.6))


def _resolve(a: Action, duration: float) -> Action:
    n = a.count
    if n is None:
        n = max(1, int((duration * float(np.clip(a.speed, 0.6, 1.6)) - PREP - SETTLE) // CYCLE))
        n = min(n, 12)
        n = max(1, n // 2) if a.style == "jack" else n  # whole jacks
    return replace(a, end=a.start + duration, count=n)


def _arm_keys(a: Action, side: int, j: int, t_crouch: float, t_off: float, t_land: float, cycle: float) -> list:
    """The arms of one take-off: swung up and back down around a jump; a jack's out-jump raises
    them and holds them up on landing wide, its in-jump brings them down on landing together."""
    flight = t_land - t_off
    if a.style != "jack":
        up, down = named("diagonal_up", side), named("back", side)
        return [(t_crouch, down), (t_off + 0.3 * flight, up), (t_land + 0.1 * cycle, named("forward_down", side))]
    up, rest = named("up", side), named("rest", side)
    if j % 2 == 0:
        return [(t_crouch, rest), (t_off + 0.45 * flight, up), (t_land + 0.1 * cycle, up)]
    return [(t_crouch, up), (t_land, rest)]


def _apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    n = _count(a)
    span = a.duration
    cycle = min(CYCLE, (span - 0.3) / (n + 0.8)) if n else CYCLE
    prep = min(PREP, 0.37 * cycle)
    share = JACK_FLIGHT if a.style == "jack" else FLIGHT  # jumping jacks are low, quick hops
    flight = share * cycle * float(np.clip(a.scale, 0.6, 1.3)) ** 0.5 * ctx.jitter(a, 0.04)
    height = GRAVITY * flight**2 / 8.0
    direction = a.direction if a.direction in HEADING else None
    step = (a.distance or DEFAULT_DISTANCE.get(direction or "", 0.0)) if direction else 0.0
    turn = np.deg2rad(a.angle or 0.0) / n
    t = buf.t
    dz_t, dz_v = [a.start], [0.0]
    flights = []
    arm_keys: dict[int, list] = {LEFT: [], RIGHT: []}
    speed = GRAVITY * flight / 2.0  # [m/s] up at take-off, down at touch-down
    push = min(2.0 * (CROUCH * a.scale**0.5 + TAKEOFF_RISE) / speed, PUSH_SHARE * cycle)  # [s]
    crouch = max(speed * push / 2.0 - TAKEOFF_RISE, 0.03)  # [m] what that push can rise from
    absorb = 2.0 * (TAKEOFF_RISE + LANDING_DEPTH) / speed  # [s]
    for j in range(n):
        t_crouch = a.start + prep + j * cycle
        t_off = t_crouch + push
        t_land = t_off + flight
        dz_t += [t_crouch, t_off]
        dz_v += [-crouch, TAKEOFF_RISE]
        dz_t += [t_land, t_land + absorb]
        dz_v += [TAKEOFF_RISE, -LANDING_DEPTH]
        flights.append((t_off, t_land))
        for side in (LEFT, RIGHT):
            arm_keys[side] += _arm_keys(a, side, j, t_crouch, t_off, t_land, cycle)
        _feet(buf, a, j, t_off, t_land, height, step, direction, turn)
    dz_t.append(min(a.end, dz_t[-1] + 0.35))
    dz_v.append(0.0)
    dz = keys(t, dz_t, dz_v)
    for t_off, t_land in flights:
        sel = (t >= t_off) & (t < t_land)
        u = (t[sel] - t_off) / (t_land - t_off)
        dz[sel] = TAKEOFF_RISE + height * 4.0 * u * (1.0 - u)
        _uniform(dz, t, t_off - push, t_off, TAKEOFF_RISE, speed)
        _uniform(dz, t, t_land + absorb, t_land, TAKEOFF_RISE, -speed)
    buf.pelvis_dz += dz
    bend = np.clip(-dz, 0.0, None) / CROUCH
    buf.add_trunk(bend, pitch=16.0)
    buf.add_pelvis(bend, pitch=10.0, dx=-0.03)
    for side in (LEFT, RIGHT):
        gesture(buf, side, a.start, a.end, arm_keys[side])


def _uniform(dz: np.ndarray, t: np.ndarray, rest: float, moving: float, height: float, speed: float) -> None:
    """In place on the pelvis heights ``dz`` (T,) [m] at times ``t``: between ``rest`` and ``moving`` [s]
    (either order) a uniform acceleration from rest to ``speed`` [m/s] at ``height`` [m] at ``moving``:
    the legs push the body to its take-off speed (or brake it from its touch-down speed), so that the
    flight between is ballistic and the feet carry no jolt of force."""
    lo, hi = min(rest, moving), max(rest, moving)
    sel = (t >= lo) & (t < hi) if moving > rest else (t >= lo) & (t <= hi)
    left = moving - t[sel]  # [s] until (negative: since) the moment of take-off or touch-down
    accel = speed / (moving - rest)  # [m/s^2]
    dz[sel] = height - speed * left + 0.5 * accel * left**2


def _feet(
    buf: PoseBuffer,
    a: Action,
    j: int,
    t_off: float,
    t_land: float,
    height: float,
    step: float,
    direction: str | None,
    turn: float,
) -> None:
    """Move the root during one flight and plan both feet through the air to their landing spots."""
    if step or turn:
        i0 = buf.frame(t_off)
        xy0, yaw0 = buf.root_xy[i0].copy(), float(buf.root_yaw[i0])
        heading = yaw0 + HEADING.get(direction or "forward", 0.0)
        w = minjerk((buf.t - t_off) / max(t_land - t_off, 1e-3))
        buf.root_xy[i0:] = xy0 + (step * w[i0:, None]) * np.array([np.cos(heading), np.sin(heading)])
        buf.root_yaw[i0:] = yaw0 + turn * w[i0:]
    hop = a.style == "hop"
    wide = a.style == "jack" and j % 2 == 0
    for side in (LEFT, RIGHT):
        plan = buf.feet[side]
        start, yaw0 = plan.placement(t_off - 1e-3)
        width = 0.24 if wide else buf.body.foot_home(side)[1] * (1 if side == LEFT else -1)
        end, yaw1 = home(buf, side, t_land, width)
        raised = side != (LEFT if a.side == "left" else RIGHT) if hop else False
        apex = 0.5 * (start + end) + np.array([0.0, 0.0, height + 0.06 + (0.15 if raised else 0.0)])
        move = FootMove(
            t0=t_off,
            t1=t_land,
            start=start,
            end=end,
            yaw0=yaw0,
            yaw1=yaw0 + float((yaw1 - yaw0 + np.pi) % (2 * np.pi) - np.pi),
            heel_rise=np.deg2rad(40.0),
            heel_time=0.1,
            path=((0.5, tuple(apex), np.deg2rad(25.0)), (0.85, tuple(end + [0.0, 0.0, 0.03]), np.deg2rad(15.0))),
        )
        plan.add(move)


def _moves(a: Action) -> tuple[float, float, float]:
    """Each jump covers its step along the direction of the jump and turns its share of the angle."""
    n = _count(a)
    direction = a.direction if a.direction in HEADING else None
    step = (a.distance or DEFAULT_DISTANCE.get(direction or "", 0.0)) if direction else 0.0
    turn = np.deg2rad(a.angle or 0.0) / n
    x = y = yaw = 0.0
    for _ in range(n):
        heading = yaw + HEADING.get(direction or "forward", 0.0)
        x, y, yaw = x + step * np.cos(heading), y + step * np.sin(heading), yaw + turn
    return x, y, yaw


JUMP = Behaviour(_natural, _apply, _resolve, lambda a: a.count is None and a.style == "jack", 0.9, _moves)
