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
    style = style_of(kind, item, p)
    common: dict[str, Any] = {"speed": p.speed, "scale": p.scale, "style": style}
    name = kind.name
    if p.in_place:
        return [
            Action(
                kind=IN_PLACE_KIND,
                style=kind.in_place or style,
                count=p.steps or p.count,
                speed=p.speed,
                scale=p.scale,
            )
        ]
    if "back_and_forth" in dirs:
        d = p.distance or 1.4
        return [
            Action(kind=name, direction="forward", distance=d, **common),
            Action(kind=name, direction="backward", distance=d, **common),
        ]
    if "left_and_right" in dirs:
        d = p.distance or 0.6
        return [
            Action(kind=SIDESTEP_KIND, direction="left", distance=d, **common),
            Action(kind=SIDESTEP_KIND, direction="right", distance=d, **common),
        ]
    sign = _sign(dirs)
    if dirs & ROUND or p.circle:
        angle = sign * abs(p.angle if p.angle is not None else 360.0)
        if p.count and p.angle is None:
            angle *= max(1, p.count)
        return [Action(kind=name, direction="circle", angle=angle, distance=p.distance, **common)]
    if "curve" in dirs:
        angle = sign * abs(p.angle if p.angle is not None else 90.0)
        return [Action(kind=name, direction="curve", angle=angle, distance=p.distance, steps=p.steps, **common)]
    if item.fixed.get("curve_from_turn"):
        angle = sign * abs(p.angle if p.angle is not None else (180.0 if dirs & {"around", "backward"} else 90.0))
        if dirs & {"forward", "straight"} or p.steps or p.distance:
            walk = Action(kind=name, direction="forward", distance=p.distance, steps=p.steps, **common)
            return [walk, Action(kind="turn", angle=angle, direction="left" if angle > 0 else "right", speed=p.speed)]
        return [Action(kind=name, direction="curve", angle=angle, **common)]
    stepping = bool(item.fixed.get("stepping"))
    steps = p.steps
    direction = "forward"
    if "backward" in dirs:
        direction = "backward"
    lateral = dirs & {"left", "right"}
    if lateral:
        lr = "left" if "left" in lateral else "right"
        if direction == "backward":
            pass
        elif stepping or "side" in dirs or item.fixed.get("lateral"):
            direction = lr
        elif "diagonal" in dirs or "forward" in dirs:
            direction = f"forward_{lr}"
        else:
            angle = sign * abs(p.angle or 90.0)
            return [Action(kind=name, direction="curve", angle=angle, distance=p.distance, steps=steps, **common)]
    elif "side" in dirs:
        direction = "left"
    if stepping and steps is None and p.distance is None and direction in ("forward", "backward"):
        steps = 2
    return [Action(kind=name, direction=direction, distance=p.distance, steps=steps, **common)]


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
