"""Resolving travel phrases: a gait along a path (straight, sideways, diagonal, curves, circles, back
and forth), turning on the spot, being pushed or stumbling, and jumps."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from harmon.motion.generators.composer.kinds.record import Kind
from harmon.motion.generators.composer.params import Params
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.resolve import style_of

if TYPE_CHECKING:
    from harmon.motion.generators.composer.clauses import Item

ROUND = frozenset({"circle", "around", "clockwise", "counterclockwise"})
SHAPES = ("spiral", "figure_eight", "zigzag")  # path shapes named by a direction word
START, BACK = "start", "back"  # walking back to the start; "back" where it came from (after travelling)
OPPOSITE = {"forward": "backward", "backward": "forward", "left": "right", "right": "left"}
IN_PLACE_KIND = "step_in_place"
SIDESTEP_KIND = "walk"  # "walks left and right": side steps whatever the gait


def _dirs(item: Item, p: Params) -> set[str]:
    return set(p.dirs) | ({item.fixed["direction"]} if "direction" in item.fixed else set())


def _sign(dirs: set[str]) -> float:
    """-1 for a path or turn to the right (clockwise), +1 to the left."""
    return -1.0 if dirs & {"right", "clockwise"} and not dirs & {"left", "counterclockwise"} else 1.0


def gait_path(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """Walking, jogging or running: the path from the direction words, a distance or a number of steps."""
    dirs = _dirs(item, p)
    common: dict[str, Any] = {"speed": p.speed, "scale": p.scale, "style": style_of(kind, item, p)}
    if p.in_place:
        style = kind.in_place or common["style"]
        return [Action(kind=IN_PLACE_KIND, style=style, count=p.steps or p.count, speed=p.speed, scale=p.scale)]
    for path in (_there_and_back, _shaped, _turning):
        found = path(kind.name, item, p, dirs, common)
        if found:
            return found
    return [_straight(kind.name, item, p, dirs, common)]


def _there_and_back(name: str, item: Item, p: Params, dirs: set[str], common: dict[str, Any]) -> list[Action]:
    """ "back and forth": forward and back the same way; "left and right": a side step each way."""
    if "back_and_forth" in dirs:
        d = p.distance or 1.4
        return [Action(kind=name, direction=way, distance=d, **common) for way in ("forward", "backward")]
    if "left_and_right" in dirs:
        d = p.distance or 0.6
        return [Action(kind=SIDESTEP_KIND, direction=way, distance=d, **common) for way in ("left", "right")]
    return []


def _shaped(name: str, item: Item, p: Params, dirs: set[str], common: dict[str, Any]) -> list[Action]:
    """A path of its own shape: circles (a count or "one and a half" of them), spirals, figure eights,
    zigzags, curves; the size named ("a radius of 2 meters", "3 meters wide") when there is one."""
    sign = _sign(dirs)
    turns = p.times if p.times is not None else (p.count or 1)
    shape = next((d for d in SHAPES if d in dirs), None)
    if shape == "spiral":
        angle = sign * abs(p.angle if p.angle is not None else 360.0 * (turns if p.times or p.count else 2))
        way = "spiral_out" if "outward" in dirs else "spiral"
        return [Action(kind=name, direction=way, angle=angle, size=p.size, **common)]
    if shape in ("zigzag", "figure_eight"):
        loop = sign * 360.0 if shape == "figure_eight" else None  # the way of the first loop
        return [Action(kind=name, direction=shape, angle=loop, distance=p.distance, size=p.size, **common)]
    if dirs & ROUND or p.circle:
        angle = sign * abs(p.angle if p.angle is not None else 360.0 * max(turns, 0.25))
        return [Action(kind=name, direction="circle", angle=angle, distance=p.distance, size=p.size, **common)]
    if "curve" in dirs:
        angle = sign * abs(p.angle if p.angle is not None else 90.0)
        return [Action(kind=name, direction="curve", angle=angle, distance=p.distance, steps=p.steps, **common)]
    return []


def _turning(name: str, item: Item, p: Params, dirs: set[str], common: dict[str, Any]) -> list[Action]:
    """ "walks a right turn": a curve; "walks forward and turns around": the walk, then the turn."""
    if not item.fixed.get("curve_from_turn"):
        return []
    sign = _sign(dirs)
    angle = sign * abs(p.angle if p.angle is not None else (180.0 if dirs & {"around", "backward"} else 90.0))
    if dirs & {"forward", "straight"} or p.steps or p.distance:
        walk = Action(kind=name, direction="forward", distance=p.distance, steps=p.steps, **common)
        return [walk, Action(kind="turn", angle=angle, direction="left" if angle > 0 else "right", speed=p.speed)]
    return [Action(kind=name, direction="curve", angle=angle, **common)]


def _straight(name: str, item: Item, p: Params, dirs: set[str], common: dict[str, Any]) -> Action:
    """Forward, backward, sideways or diagonally; a gentle curve for a bare "left" or "right"; back to
    the start for "back to the starting point" ("walks back" after walking somewhere: see ``returns``)."""
    stepping = bool(item.fixed.get("stepping"))
    told = p.distance is not None or p.steps is not None
    if p.target == START or item.fixed.get("returning") or (p.back and not stepping and not told):
        return Action(kind=name, direction="backward", target=START if p.target == START else BACK, **common)
    direction = "backward" if "backward" in dirs else "forward"
    lateral = dirs & {"left", "right"}
    if lateral and direction == "forward":
        lr = "left" if "left" in lateral else "right"
        if stepping or "side" in dirs or item.fixed.get("lateral"):
            direction = lr
        elif "diagonal" in dirs or "forward" in dirs:
            direction = f"forward_{lr}"
        else:
            angle = _sign(dirs) * abs(p.angle or 90.0)
            return Action(kind=name, direction="curve", angle=angle, distance=p.distance, steps=p.steps, **common)
    elif "side" in dirs and not lateral:
        direction = "left"
    steps = 2 if stepping and not told and direction in ("forward", "backward") else p.steps
    return Action(kind=name, direction=direction, distance=p.distance, steps=steps, **common)


def turn_on_spot(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """Turning: by the degrees named, or a quarter turn to a side, a half turn around, whole spins."""
    dirs = _dirs(item, p)
    right = bool(dirs & {"right", "clockwise"}) and not dirs & {"left", "counterclockwise"}
    if p.angle is not None:
        magnitude = abs(p.angle)
    elif "angle_abs" in item.fixed:
        magnitude = float(item.fixed["angle_abs"]) * max(1, p.count or 1)
    elif dirs & {"circle"} or p.circle:
        magnitude = 360.0
    elif dirs & {"around", "backward"}:
        magnitude = 180.0
    elif dirs & {"left", "right", "clockwise", "counterclockwise", "side"}:
        magnitude = 90.0
    else:
        magnitude = 180.0
    angle = -magnitude if right else magnitude
    return [
        Action(
            kind=kind.name,
            angle=angle,
            direction="right" if right else "left",
            speed=p.speed,
            style=item.fixed.get("style"),
        )
    ]


def thrown(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """Pushed or stumbling: the body goes away from where the push came from, or the way named."""
    direction: str | None
    if p.source:
        direction = OPPOSITE.get(p.source, "backward") if p.source in OPPOSITE else "left"
    else:
        direction = p.first_dir("forward", "backward", "left", "right") or kind.direction
        if kind.side_is_direction and p.side(None) in ("left", "right"):
            direction = p.side(None)
    return [Action(kind=kind.name, direction=direction, scale=p.scale, distance=p.distance)]


def jump(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """A jump in place or to a side, turning in the air ("jumps around"), a hop on one leg."""
    direction = p.first_dir("forward", "backward", "left", "right", "side")
    if direction == "side":
        direction = "left"
    style = item.fixed.get("style") or ("hop" if "one" in p.sides and p.limb == "leg" else None)
    angle = p.angle if p.angle is not None else (360.0 if "around" in p.dirs else None)
    if angle is not None and set(p.dirs) & {"right", "clockwise"} and direction != "right":
        angle = -abs(angle)
    side = p.side(None) if style == "hop" else None
    return [
        Action(
            kind=kind.name,
            direction=direction,
            count=p.count,
            distance=p.distance,
            angle=angle,
            speed=p.speed,
            scale=p.scale,
            style=style,
            side=side,
        )
    ]
