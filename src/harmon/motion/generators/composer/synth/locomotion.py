"""Walking, jogging, running (straight, backward, sideways, along arcs and circles) and turning on the spot.

Each action writes the root path (ground point and heading) from its start on, then plans the
footsteps that carry the body along it (see ``gait``).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import LEFT, RIGHT, PoseBuffer
from harmon.motion.generators.composer.synth.gait import GAITS, Gait, StepWindow, step_time, take_steps
from harmon.motion.generators.composer.synth.timing import envelope, ramp

CIRCLE_RADIUS = 0.9  # [m] of a circle walked at normal size
DEFAULT_DISTANCE = {
    "walk": 2.6,
    "jog": 4.5,
    "run": 6.5,
    "back": 1.6,
    "side": 0.9,
    "sneak": 1.6,
    "march": 2.4,
    "climb": 2.0,
}
HEADING = {  # direction of travel relative to the body's heading [rad]
    "forward": 0.0,
    "backward": np.pi,
    "left": np.pi / 2,
    "right": -np.pi / 2,
    "forward_left": np.pi / 4,
    "forward_right": -np.pi / 4,
    "backward_left": 3 * np.pi / 4,
    "backward_right": -3 * np.pi / 4,
}
CURVED = ("circle", "around", "curve")
CLOSE_GAP = 0.35  # [s] a following locomotion starting sooner continues the stepping


def curved(a: Action) -> bool:
    return a.direction in CURVED


def gait_of(a: Action) -> Gait:
    """The gait of a walk: its style ("sneak", "march", ...), else its direction, else walking."""
    if a.style in GAITS:
        return GAITS[a.style]
    if not curved(a) and a.direction:
        if a.direction.startswith("backward"):
            return GAITS["back"]
        if a.direction in ("left", "right"):
            return GAITS["side"]
    return GAITS["walk"]


def arc_angle(a: Action) -> float:
    """[deg] signed heading change along the path (+ left)."""
    if a.angle is not None:
        return float(a.angle)
    if a.direction in ("circle", "around"):
        return 360.0
    if a.direction == "curve":
        return 90.0
    return 0.0


def travel(a: Action, g: Gait) -> float:
    """[m] path length the action covers in gait ``g``."""
    if a.distance is not None:
        return float(a.distance)
    if a.direction in ("circle", "around"):
        return np.deg2rad(abs(arc_angle(a))) * CIRCLE_RADIUS * float(np.clip(a.scale, 0.5, 2.0))
    if a.steps:
        return a.steps * g.speed * a.speed * step_time(g, a.speed)
    return DEFAULT_DISTANCE[g.name] * float(np.clip(a.scale, 0.4, 2.5))


def _natural(a: Action, g: Gait) -> float:
    return travel(a, g) / (g.speed * float(np.clip(a.speed, 0.3, 2.5))) + g.ramp


def _flexible(a: Action) -> bool:
    return a.distance is None and a.steps is None and a.direction not in ("circle", "around")


def _resolve(a: Action, duration: float, g: Gait) -> Action:
    if _flexible(a):
        distance = g.speed * float(np.clip(a.speed, 0.3, 2.5)) * max(duration - g.ramp, 0.2)
    else:
        distance = travel(a, g)
    angle = arc_angle(a) if curved(a) else a.angle
    return replace(a, end=a.start + duration, distance=round(float(distance), 3), angle=angle)


def _lead(a: Action, ctx: Context) -> int:
    if a.direction in ("left", "forward_left", "backward_left"):
        return LEFT
    if a.direction in ("right", "forward_right", "backward_right"):
        return RIGHT
    if curved(a):
        return LEFT if arc_angle(a) > 0 else RIGHT
    return int(ctx.rng(a).integers(2))


def _closing(a: Action, ctx: Context) -> bool:
    nxt = ctx.next_locomotion_start(a)
    return nxt is None or nxt > a.end + CLOSE_GAP


def write_path(
    buf: PoseBuffer, start: float, end: float, distance: float, heading: float, turn: float, ramp_time: float
) -> float:
    """Write a root path of ``distance`` [m] travelled at ``heading`` [rad] relative to the body,
    turning the body by ``turn`` [rad] along the way; returns the cruise speed [m/s]."""
    t = buf.t
    span = max(end - start, 1e-3)
    rt = min(ramp_time, span / 2.5)
    speed = envelope(t, start, end, rt)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) / buf.fps)])
    s = s * (distance / s[-1]) if s[-1] > 1e-9 else np.zeros_like(s)
    i0 = buf.frame(start)
    xy0, yaw0 = buf.root_xy[i0].copy(), float(buf.root_yaw[i0])
    s = s - s[i0]
    s[:i0] = 0.0
    kappa = turn / distance if distance > 1e-6 else 0.0
    yaw = yaw0 + kappa * s
    ds = np.diff(s, prepend=s[0])
    mid = yaw - 0.5 * kappa * ds + heading
    xy = xy0 + np.cumsum(ds[:, None] * np.stack([np.cos(mid), np.sin(mid)], axis=-1), axis=0)
    buf.root_xy[i0:] = xy[i0:]
    buf.root_yaw[i0:] = yaw[i0:]
    return distance / max(span - rt, 1e-3)


def _walk_apply(a: Action, buf: PoseBuffer, ctx: Context, g: Gait) -> None:
    distance = travel(a, g)
    heading = 0.0 if curved(a) else HEADING.get(a.direction or "forward", 0.0)
    turn = np.deg2rad(arc_angle(a)) if curved(a) else 0.0
    speed = write_path(buf, a.start, a.end, distance, heading, turn, g.ramp)
    window = StepWindow(a.start, a.end, g, float(np.clip(speed / g.speed, 0.4, 2.0)))
    take_steps(buf, window, _lead(a, ctx), _closing(a, ctx))
    ctx.windows.append(window)


# --- turning on the spot ---------------------------------------------------------------------------


def _turn_angle(a: Action) -> float:
    if a.angle is not None:
        return float(a.angle)
    sign = -1.0 if a.direction == "right" else 1.0
    return sign * (180.0 if a.direction in ("around", "back", None) else 90.0)


def _turn_natural(a: Action) -> float:
    fast = 2.2 if a.style == "spin" else 1.0
    return 0.5 + abs(_turn_angle(a)) / (115.0 * fast * float(np.clip(a.speed, 0.4, 2.5)))


def _turn_resolve(a: Action, duration: float) -> Action:
    angle = _turn_angle(a)
    return replace(a, end=a.start + duration, angle=angle, direction="left" if angle > 0 else "right")


def _turn_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    angle = np.deg2rad(_turn_angle(a))
    i0 = buf.frame(a.start)
    t = buf.t
    w = ramp(t, a.start + 0.05, a.end - 0.1)
    buf.root_yaw[i0:] = buf.root_yaw[i0] + angle * w[i0:]
    buf.root_xy[i0:] = buf.root_xy[i0]
    g = GAITS["turn"]
    tempo = 1.6 if a.style == "spin" else float(np.clip(a.speed, 0.5, 2.0))
    window = StepWindow(a.start, a.end, g, tempo)
    take_steps(buf, window, LEFT if angle > 0 else RIGHT, _closing(a, ctx))
    ctx.windows.append(window)
    # the head leads the turn
    look = np.clip(angle * 0.35, -np.deg2rad(30), np.deg2rad(30))
    buf.neck[:, 2] += look * envelope(t, a.start - 0.15, a.start + 0.6 * (a.end - a.start), 0.3)


def walking(gait: str | None = None) -> Behaviour:
    """Locomotion along a path in ``gait`` ("jog", "run"); ``None``: the walk's style and direction choose."""

    def chosen(a: Action) -> Gait:
        return GAITS[gait] if gait is not None else gait_of(a)

    return Behaviour(
        natural=lambda a: _natural(a, chosen(a)),
        apply=lambda a, buf, ctx: _walk_apply(a, buf, ctx, chosen(a)),
        resolve=lambda a, duration: _resolve(a, duration, chosen(a)),
        flexible=_flexible,
        min_duration=0.8,
    )


WALK = walking()
JOG = walking("jog")
RUN = walking("run")
TURN = Behaviour(_turn_natural, _turn_apply, _turn_resolve, min_duration=0.6)
