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
from harmon.motion.generators.composer.synth.paths import PathShape, end_pose, straight, write_shape
from harmon.motion.generators.composer.synth.timing import envelope, ramp

CIRCLE_RADIUS = 0.9  # [m] of a circle walked at normal size
LOOP_RADIUS = 0.75  # [m] of each loop of a figure eight at normal size
SPIRAL_RADIUS = 1.3  # [m] outer radius of a spiral at normal size
SPIRAL_INNER = 0.3  # inner radius of a spiral / its outer radius
SPIRAL_TURNS = 720.0  # [deg] turned along a spiral when not told
ZIGZAG_LEGS = 4  # straight legs of a zigzag when not told
ZIGZAG_SWING = 40.0  # [deg] each leg off the zigzag's direction when no width is told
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
SHAPED = ("zigzag", "figure_eight", "spiral", "spiral_out")  # paths of their own shape
LATERAL_ACCEL = 0.6  # [m/s^2] the sideways acceleration a walker allows on a curve: tighter curves are walked slower
CLOSE_GAP = 0.35  # [s] a following locomotion starting sooner continues the stepping
RETURN = "start"  # the target of a walk back to where the motion started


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
    if a.direction in ("spiral", "spiral_out"):
        return SPIRAL_TURNS
    return 0.0


def _size(a: Action) -> float:
    return float(np.clip(a.scale, 0.5, 2.0))


def _shape(a: Action, g: Gait) -> PathShape:
    """The path of a walk (its length in metres of the body)."""
    turn = np.deg2rad(arc_angle(a))
    if a.direction in ("circle", "around"):
        radius = a.size / 2.0 if a.size else CIRCLE_RADIUS * _size(a)
        return PathShape("arc", a.distance or abs(turn) * radius, turn=turn)
    if a.direction == "figure_eight":
        radius = a.size / 4.0 if a.size else LOOP_RADIUS * _size(a)
        return PathShape("figure_eight", a.distance or 4.0 * np.pi * radius, turn=np.sign(a.angle or 1.0))
    if a.direction in ("spiral", "spiral_out"):
        outer = a.size / 2.0 if a.size else SPIRAL_RADIUS * _size(a)
        ratio = SPIRAL_INNER if a.direction == "spiral" else 1.0 / SPIRAL_INNER
        start = outer if a.direction == "spiral" else outer * SPIRAL_INNER
        return PathShape("spiral", abs(turn) * start * (1.0 + ratio) / 2.0, turn=turn, ratio=ratio)
    if a.direction == "zigzag":
        return _zigzag(a, g)
    length = _length(a, g)
    if curved(a):
        return PathShape("arc", length, turn=turn)
    return straight(length)


def _zigzag(a: Action, g: Gait) -> PathShape:
    """Legs of equal length swinging to either side of the way ahead: ``distance`` is the way gained,
    ``size`` the width from side to side, ``count`` the legs."""
    legs = int(a.count) if a.count and a.count >= 2 else ZIGZAG_LEGS
    ahead = a.distance or DEFAULT_DISTANCE[g.name] * float(np.clip(a.scale, 0.4, 2.5))
    swing = np.arctan(a.size * legs / ahead) if a.size else np.deg2rad(ZIGZAG_SWING)
    swing = float(np.clip(swing, np.deg2rad(15.0), np.deg2rad(70.0)))
    return PathShape("zigzag", ahead / np.cos(swing), legs=legs, swing=swing)


def _length(a: Action, g: Gait) -> float:
    if a.distance is not None:
        return float(a.distance)
    if a.steps:
        return a.steps * g.speed * a.speed * step_time(g, a.speed)
    return DEFAULT_DISTANCE[g.name] * float(np.clip(a.scale, 0.4, 2.5))


def travel(a: Action, g: Gait) -> float:
    """[m] path length the action covers in gait ``g``."""
    return _shape(a, g).length


def walk_moves(a: Action, g: Gait) -> tuple[float, float, float]:
    """(x, y, heading change) [m, m, rad] of the walk's end, in the frame of its start."""
    offset = 0.0 if curved(a) or a.direction in SHAPED else HEADING.get(a.direction or "forward", 0.0)
    return end_pose(_shape(a, g), offset)


def cruise_speed(a: Action, g: Gait) -> float:
    """[m/s] the walk's speed along its path: the gait's, scaled by the text's, and on a curve at most
    what keeps the sideways acceleration at its tightest radius within ``LATERAL_ACCEL`` (a circle of
    0.9 m radius at 0.73 m/s): the body leans into a curve, and its ZMP moves out by ``height * a / g``."""
    speed = g.speed * float(np.clip(a.speed, 0.3, 2.5))
    radius = _shape(a, g).tightest_radius()
    return speed if radius is None else min(speed, float(np.sqrt(LATERAL_ACCEL * radius)))


def _natural(a: Action, g: Gait) -> float:
    return travel(a, g) / cruise_speed(a, g) + g.ramp


def _flexible(a: Action) -> bool:
    fixed = a.direction in ("circle", "around", *SHAPED) or a.target == RETURN
    return a.distance is None and a.steps is None and not fixed


def _resolve(a: Action, duration: float, g: Gait) -> Action:
    if _flexible(a):
        distance = cruise_speed(a, g) * max(duration - g.ramp, 0.2)
    elif a.direction == "zigzag":
        distance = a.distance or _zigzag(a, g).length * np.cos(_zigzag(a, g).swing)
    else:
        distance = travel(a, g)
    angle = arc_angle(a) if curved(a) or a.direction in ("spiral", "spiral_out") else a.angle
    return replace(a, end=a.start + duration, distance=round(float(distance), 3), angle=angle)


def _lead(a: Action, ctx: Context) -> int:
    if a.direction in ("left", "forward_left", "backward_left"):
        return LEFT
    if a.direction in ("right", "forward_right", "backward_right"):
        return RIGHT
    if curved(a) or a.direction in SHAPED:
        return LEFT if arc_angle(a) >= 0 else RIGHT
    return int(ctx.rng(a).integers(2))


def _closing(a: Action, ctx: Context) -> bool:
    nxt = ctx.next_locomotion_start(a)
    return nxt is None or nxt > a.end + CLOSE_GAP


def write_path(
    buf: PoseBuffer, start: float, end: float, distance: float, heading: float, turn: float, ramp_time: float
) -> float:
    """Write a root path of ``distance`` [m] travelled at ``heading`` [rad] relative to the body,
    turning the body by ``turn`` [rad] along the way; returns the cruise speed [m/s]."""
    return write_shape(buf, start, end, PathShape("arc", distance, turn=turn), heading, ramp_time)


def _to_start(buf: PoseBuffer, start: float) -> tuple[PathShape, float]:
    """The straight way back to where the motion started, from the root at ``start`` [s]: the path
    and its direction [rad] relative to the body's heading."""
    xy, yaw = buf.root_at(start)
    back = buf.root_xy[0] - xy
    return straight(float(np.linalg.norm(back))), float(np.arctan2(back[1], back[0]) - yaw)


def _walk_apply(a: Action, buf: PoseBuffer, ctx: Context, g: Gait) -> None:
    if a.target == RETURN:
        shape, offset = _to_start(buf, a.start)
    else:
        shape = _shape(a, g)
        offset = 0.0 if curved(a) or a.direction in SHAPED else HEADING.get(a.direction or "forward", 0.0)
    speed = write_shape(buf, a.start, a.end, shape, offset, g.ramp)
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
        moves=lambda a: walk_moves(a, chosen(a)),
    )


WALK = walking()
JOG = walking("jog")
RUN = walking("run")
TURN = Behaviour(
    _turn_natural, _turn_apply, _turn_resolve, min_duration=0.6, moves=lambda a: (0.0, 0.0, np.deg2rad(_turn_angle(a)))
)
