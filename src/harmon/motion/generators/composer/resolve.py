"""Body phrases to plan actions: each kind's side, direction, count, angle and style from its modifiers."""

from __future__ import annotations

from typing import Any

from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.clauses import Item
from harmon.motion.generators.composer.params import Params
from harmon.motion.generators.composer.plan import Action

INSTRUMENTS = {
    "guitar": "guitar",
    "guitarist": "guitar",
    "strum": "guitar",
    "bass": "guitar",
    "violin": "violin",
    "violinist": "violin",
    "cello": "violin",
    "drum": "drums",
    "drummer": "drums",
    "piano": "piano",
    "pianist": "piano",
    "keyboard": "piano",
    "flute": "flute",
    "trumpet": "trumpet",
    "saxophone": "trumpet",
    "trombone": "trumpet",
    "triangle": "triangle",
    "harp": "guitar",
}
SPORTS = {
    "golf": "golf",
    "putt": "golf",
    "tennis": "tennis",
    "racket": "tennis",
    "racquet": "tennis",
    "badminton": "tennis",
    "baseball": "bat",
    "bat": "bat",
    "cricket": "bat",
    "hockey": "golf",
    "club": "golf",
}
BOTH_BY_DEFAULT = frozenset(
    {
        "clap",
        "push",
        "pull",
        "catch",
        "cross_arms",
        "shrug",
        "hug",
        "spread",
        "cheer",
        "stretch",
        "arm_circles",
        "flap",
        "swim",
        "row",
        "juggle",
        "carry",
        "swing_arms",
        "rub",
    }
)
BOTH_TARGETS = frozenset({"hips", "waist", "face", "eyes", "ear", "head_top", "knees"})


def _travel(kind: str, item: Item, m: Params, last_side: str | None) -> list[Action]:
    dirs = set(m.dirs) | ({item.fixed["direction"]} if "direction" in item.fixed else set())
    style = item.fixed.get("style") or m.style
    if kind == "walk" and style not in (None, "sneak", "march", "climb"):
        style = None
    common: dict[str, Any] = {"speed": m.speed, "scale": m.scale, "style": style}
    if m.in_place:
        return [
            Action(
                kind="step_in_place",
                style={"jog": "jog", "run": "jog"}.get(kind, style),
                count=m.steps or m.count,
                **{k: common[k] for k in ("speed", "scale")},
            )
        ]
    if "back_and_forth" in dirs:
        d = m.distance or 1.4
        return [
            Action(kind=kind, direction="forward", distance=d, **common),
            Action(kind=kind, direction="backward", distance=d, **common),
        ]
    if "left_and_right" in dirs:
        d = m.distance or 0.6
        return [
            Action(kind="walk", direction="left", distance=d, **common),
            Action(kind="walk", direction="right", distance=d, **common),
        ]
    sign = -1.0 if dirs & {"right", "clockwise"} and not dirs & {"left", "counterclockwise"} else 1.0
    if dirs & {"circle", "around", "clockwise", "counterclockwise"} or m.circle:
        angle = sign * abs(m.angle if m.angle is not None else 360.0)
        if m.count and m.angle is None:
            angle *= max(1, min(m.count, 4))
        return [Action(kind=kind, direction="circle", angle=angle, distance=m.distance, **common)]
    if "curve" in dirs:
        angle = sign * abs(m.angle if m.angle is not None else 90.0)
        return [Action(kind=kind, direction="curve", angle=angle, distance=m.distance, steps=m.steps, **common)]
    if item.fixed.get("curve_from_turn"):
        angle = sign * abs(m.angle if m.angle is not None else (180.0 if dirs & {"around", "backward"} else 90.0))
        if dirs & {"forward", "straight"} or m.steps or m.distance:
            walk = Action(kind=kind, direction="forward", distance=m.distance, steps=m.steps, **common)
            return [walk, Action(kind="turn", angle=angle, direction="left" if angle > 0 else "right", speed=m.speed)]
        return [Action(kind=kind, direction="curve", angle=angle, **common)]
    stepping = bool(item.fixed.get("stepping"))
    steps = m.steps
    direction = "forward"
    if dirs & {"backward"} or (item.fixed.get("direction") == "backward"):
        direction = "backward"
    lateral = dirs & {"left", "right"}
    if lateral:
        lr = "left" if "left" in lateral else "right"
        if direction == "backward":
            pass
        elif stepping or "side" in dirs or (kind == "walk" and item.matched[:1] in (["move"], ["shift"], ["slide"])):
            direction = lr
        elif "diagonal" in dirs or "forward" in dirs:
            direction = f"forward_{lr}"
        else:
            return [
                Action(
                    kind=kind,
                    direction="curve",
                    angle=sign * abs(m.angle or 90.0),
                    distance=m.distance,
                    steps=steps,
                    **common,
                )
            ]
    elif "side" in dirs:
        direction = "left"
    if stepping and steps is None and m.distance is None and direction in ("forward", "backward"):
        steps = 2
    if (
        kind == "walk"
        and style is None
        and dirs & {"up", "down"}
        and any(w in ("climb", "stair", "ascend", "descend") for w in item.matched)
    ):
        common["style"] = "climb"
    return [Action(kind=kind, direction=direction, distance=m.distance, steps=steps, **common)]


def _turn(kind: str, item: Item, m: Params, last_side: str | None) -> list[Action]:
    dirs = set(m.dirs) | ({item.fixed["direction"]} if "direction" in item.fixed else set())
    right = bool(dirs & {"right", "clockwise"}) and not dirs & {"left", "counterclockwise"}
    if m.angle is not None:
        magnitude = abs(m.angle)
    elif "angle_abs" in item.fixed:
        magnitude = float(item.fixed["angle_abs"]) * max(1, min(m.count or 1, 4))
    elif dirs & {"circle"} or m.circle:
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
            kind="turn",
            angle=angle,
            direction="right" if right else "left",
            speed=m.speed,
            style=item.fixed.get("style"),
        )
    ]


def _pushed(kind: str, item: Item, m: Params, last_side: str | None) -> list[Action]:
    opposite = {"forward": "backward", "backward": "forward", "left": "right", "right": "left"}
    if m.source:
        direction = opposite.get(m.source, "backward") if m.source in opposite else "left"
    else:
        direction = m.first_dir("forward", "backward", "left", "right") or (
            "forward" if kind == "stumble" else "backward"
        )
        if kind == "pushed" and m.side(None) in ("left", "right"):
            direction = m.side(None)
    return [Action(kind=kind, direction=direction, scale=m.scale, distance=m.distance)]


def _jump(kind: str, item: Item, m: Params, last_side: str | None) -> list[Action]:
    direction = m.first_dir("forward", "backward", "left", "right", "side")
    if direction == "side":
        direction = "left"
    style = item.fixed.get("style") or ("hop" if "one" in m.sides and m.limb == "leg" else None)
    angle = m.angle if m.angle is not None else (360.0 if "around" in m.dirs else None)
    if angle is not None and set(m.dirs) & {"right", "clockwise"} and direction != "right":
        angle = -abs(angle)
    side = m.side(None) if style == "hop" else None
    return [
        Action(
            kind="jump",
            direction=direction,
            count=m.count,
            distance=m.distance,
            angle=angle,
            speed=m.speed,
            scale=m.scale,
            style=style,
            side=side,
        )
    ]


def _legs(kind: str, item: Item, m: Params, last_side: str | None) -> list[Action]:
    side = m.side("right", last_side)
    style = item.fixed.get("style")
    if kind == "kick":
        direction = m.first_dir("forward", "side", "backward", "left", "right", "up") or "forward"
        if direction in ("left", "right"):
            side, direction = direction, "side"
        if direction == "up":
            direction, m.scale = "forward", m.scale * 1.1
        return [Action(kind="kick", side=side, direction=direction, count=m.count, speed=m.speed, scale=m.scale)]
    if kind == "lift_leg":
        named = next((w for w in item.matched if w in ("left", "right")), None)
        chosen = named or m.side(None, last_side)
        if item.fixed.get("stance"):
            lifted = {"left": "right", "right": "left"}.get(chosen or "", "left")
        else:
            lifted = chosen if chosen in ("left", "right") else "right"
        d = m.first_dir("side", "backward", "forward", "left", "right")
        if d in ("side", "left", "right") and style != "one_leg":
            style = "side"
        elif d == "backward":
            style = "back"
        return [Action(kind="lift_leg", side=lifted, style=style, hold=m.hold, scale=m.scale, speed=m.speed)]
    if kind == "lunge":
        direction = m.first_dir("forward", "backward", "left", "right", "side") or "forward"
        return [Action(kind="lunge", side=side, direction=direction, style=style, scale=m.scale)]
    if kind == "step_in_place":
        return [Action(kind="step_in_place", style=style, count=m.steps or m.count, speed=m.speed, side=None)]
    return [Action(kind=kind, side=m.side(None, last_side), count=m.count, speed=m.speed)]


def _posture(kind: str, item: Item, m: Params, last_side: str | None) -> list[Action]:
    if kind in ("squat", "crouch", "sit", "kneel"):
        return [
            Action(kind=kind, count=m.count, scale=m.scale, hold=m.hold, speed=m.speed, style=item.fixed.get("style"))
        ]
    if kind in ("bend", "lean", "twist", "dodge"):
        direction = m.first_dir("forward", "backward", "left", "right", "down", "side")
        if direction == "down":
            direction, m.scale = "forward", m.scale * 1.1
        if direction == "side":
            direction = "left" if kind == "bend" else direction
        return [
            Action(
                kind=kind,
                direction=direction,
                count=m.count,
                scale=m.scale * item.fixed.get("scale", 1.0),
                hold=m.hold,
                speed=m.speed,
            )
        ]
    if kind == "bow":
        return [Action(kind="bow", angle=m.angle, scale=m.scale, hold=m.hold, speed=m.speed)]
    return [Action(kind=kind, hold=m.hold, scale=m.scale, speed=m.speed, count=m.count, style=item.fixed.get("style"))]


def _dance(kind: str, item: Item, m: Params, last_side: str | None) -> list[Action]:
    style = item.fixed.get("style")
    return [Action(kind="dance", style=style, speed=m.speed, scale=m.scale, hold=m.hold)]


def _arms(kind: str, item: Item, m: Params, last_side: str | None) -> list[Action]:
    default = "both" if kind in BOTH_BY_DEFAULT else "right"
    if "them" in item.matched:
        m.plural = True  # "takes them up": the arms
    side = (
        m.side(None, last_side)
        or ("both" if m.plural else None)
        or (last_side if default == "right" and last_side else default)
    )
    common: dict[str, Any] = {"speed": m.speed, "scale": m.scale, "hold": m.hold, "count": m.count}
    if kind == "spread" and m.first_dir("up", "forward") and not m.first_dir("side"):
        kind = "raise"  # "stretches the arms above the head", "extends the arms forward"
    if kind == "raise":
        direction = (
            item.fixed.get("direction") or m.first_dir("up", "forward", "side", "left_and_right", "down") or "up"
        )
        if direction == "left_and_right":
            direction, side = "side", "both"
        if direction == "side" and m.first_dir("up") and not m.first_dir("side"):
            direction = "up"
        return [Action(kind="raise", side=side, direction=direction, **common)]
    if kind in ("point", "reach"):
        direction = m.first_dir("forward", "left", "right", "up", "down", "backward", "side") or "forward"
        if m.target in ("floor", "ground"):
            direction = "down"
        return [Action(kind=kind, side=side, direction=direction, target=m.target, **common)]
    if kind == "hands_on":
        part = (
            next((w for w in item.matched if w in lx.BODY_PARTS), None)
            or item.fixed.get("target")
            or m.target
            or "hips"
        )
        target = lx.TARGET_ALIASES.get(part, part)
        if any(w in ("cover",) for w in item.matched) and target == "eyes":
            target = "face"
        default = "both" if target in BOTH_TARGETS else "right"
        return [Action(kind="hands_on", side=m.side(default, last_side), target=target, **common)]
    if kind == "punch":
        style = item.fixed.get("style") or (
            "boxing" if any(w in ("boxing", "spar", "kickbox", "kickboxing", "karate") for w in item.matched) else None
        )
        direction = m.first_dir("forward", "up", "left", "right", "down") or "forward"
        return [
            Action(
                kind="punch",
                side=m.side("right", last_side),
                direction=direction,
                style=style,
                count=m.count,
                speed=m.speed,
                scale=m.scale,
            )
        ]
    if kind == "throw":
        direction = m.first_dir("forward", "up", "down", "backward") or "forward"
        return [
            Action(
                kind="throw",
                side=m.side("right", last_side) if side != "both" else "right",
                direction=direction,
                speed=m.speed,
            )
        ]
    if kind == "swing":
        style = item.fixed.get("style") or next((SPORTS[w] for w in item.matched if w in SPORTS), "golf")
        return [Action(kind="swing", side=side if side in ("left", "right") else "right", style=style, speed=m.speed)]
    if kind == "play":
        style = (
            next((INSTRUMENTS[w] for w in item.matched if w in INSTRUMENTS), None)
            or item.fixed.get("style")
            or "guitar"
        )
        return [
            Action(kind="play", side=m.side(None, last_side), style=style, count=m.count, speed=m.speed, hold=m.hold)
        ]
    if kind in ("wipe", "pick_up", "put_down"):
        target = m.target
        if kind != "wipe" and target in ("floor", "ground"):
            target = "floor"
        return [Action(kind=kind, side=side, target=target, **common)]
    if kind == "stretch":
        direction = m.first_dir("side", "up", "left", "right")
        return [Action(kind="stretch", side=side, direction=direction, **common)]
    if kind == "clap":
        return [Action(kind="clap", side="both", direction=m.first_dir("up"), **common)]
    if kind == "arm_circles":
        return [Action(kind=kind, side=side, direction=m.first_dir("forward", "backward"), **common)]
    return [Action(kind=kind, side=side, **common)]


def generic(kind: str, item: Item, m: Params, last_side: str | None) -> list[Action]:
    return [Action(kind=kind, side=m.side(None, last_side), count=m.count, speed=m.speed, scale=m.scale, hold=m.hold)]


RESOLVERS = {
    **dict.fromkeys(("walk", "jog", "run"), _travel),
    "turn": _turn,
    "pushed": _pushed,
    "stumble": _pushed,
    "jump": _jump,
    "dance": _dance,
    **dict.fromkeys(("kick", "lift_leg", "lunge", "step_in_place", "stomp"), _legs),
    **dict.fromkeys(
        (
            "squat",
            "crouch",
            "sit",
            "kneel",
            "bend",
            "lean",
            "twist",
            "dodge",
            "bow",
            "rise",
            "sway",
            "stand",
            "balance",
        ),
        _posture,
    ),
    **{k: _arms for k, fam in lx.FAMILY.items() if fam == "arms"},
}
