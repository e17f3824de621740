"""Recognised phrases to untimed plan entries: actions with their side, direction, count, angle...

Each clause becomes a list of entries (``Action``, ``HeadCue`` or ``HandCue`` with zero times);
the scheduler decides which run together and when.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from harmon.motion.generators.composer import lexicon as lx
from harmon.motion.generators.composer.parser import Clause, Item
from harmon.motion.generators.composer.plan import Action, HandCue, HeadCue

Entry = Action | HeadCue | HandCue
TRAVEL_DIRS = ("forward", "backward", "left", "right", "side", "diagonal", "circle", "around", "curve", "clockwise", "counterclockwise", "back_and_forth", "left_and_right")
INSTRUMENTS = {"guitar": "guitar", "guitarist": "guitar", "strum": "guitar", "bass": "guitar", "violin": "violin", "violinist": "violin", "cello": "violin", "drum": "drums", "drummer": "drums", "piano": "piano", "pianist": "piano", "keyboard": "piano", "flute": "flute", "trumpet": "trumpet", "saxophone": "trumpet", "trombone": "trumpet", "triangle": "triangle", "harp": "guitar"}
SPORTS = {"golf": "golf", "putt": "golf", "tennis": "tennis", "racket": "tennis", "racquet": "tennis", "badminton": "tennis", "baseball": "bat", "bat": "bat", "cricket": "bat", "hockey": "golf", "club": "golf"}
BOTH_BY_DEFAULT = frozenset({"clap", "push", "pull", "catch", "cross_arms", "shrug", "hug", "spread", "cheer", "stretch", "arm_circles", "flap", "swim", "row", "juggle", "carry", "swing_arms", "rub"})
BOTH_TARGETS = frozenset({"hips", "waist", "face", "eyes", "ear", "head_top", "knees"})


@dataclass
class Mods:
    """The modifiers of one phrase, gathered."""

    sides: list[str] = field(default_factory=list)
    dirs: list[str] = field(default_factory=list)
    count: int | None = None
    steps: int | None = None
    distance: float | None = None
    angle: float | None = None
    speed: float = 1.0
    scale: float = 1.0
    hold: float | None = None
    target: str | None = None
    style: str | None = None
    source: str | None = None
    in_place: bool = False
    plural: bool = False
    circle: bool = False
    limb: str | None = None

    @classmethod
    def of(cls, item: Item) -> Mods:
        m = cls()
        for key, value in item.mods:
            if key == "side":
                m.sides.append(value)
            elif key == "direction":
                m.dirs.append(value)
            elif key == "speed":
                m.speed *= float(value)
            elif key == "scale":
                m.scale *= float(value)
            elif key in ("count", "steps", "distance", "angle", "hold", "target", "style", "source", "limb"):
                if getattr(m, key) is None:
                    setattr(m, key, value)
            elif key in ("in_place", "plural", "circle"):
                setattr(m, key, True)
        fixed = item.fixed
        if "speed" in fixed:
            m.speed *= float(fixed["speed"])
        if "scale" in fixed:
            m.scale *= float(fixed["scale"])
        m.speed = float(min(max(m.speed, 0.4), 2.0))
        m.scale = float(min(max(m.scale, 0.4), 1.8))
        return m

    def side(self, default: str | None, previous: str | None = None) -> str | None:
        named = set(self.sides)
        if "other" in named and previous in ("left", "right"):
            named.discard("other")
            named.add("left" if previous == "right" else "right")
        if {"left", "right"} <= named or "both" in named or "alternate" in named:
            return "both"
        for s in ("left", "right"):
            if s in named:
                return s
        if self.plural and default is not None:
            return "both"
        return default

    def first_dir(self, *allowed: str) -> str | None:
        return next((d for d in self.dirs if d in allowed), None)


@dataclass
class Interpreted:
    """One clause after interpretation."""

    relation: str
    entries: list[tuple[Entry, Item]]
    unparsed: list[str]
    repeat: bool = False
    text: str = ""


def interpret(clauses: list[Clause]) -> list[Interpreted]:
    out = []
    last_side: str | None = None
    for clause in clauses:
        entries: list[tuple[Entry, Item]] = []
        items = [it for it in clause.items if not it.negated]
        strong = [it for it in items if not it.weak]
        arm_items = [it for it in items if it.family == "arms"]
        for item in items:
            if item.weak and (strong or _weak_walk_rejected(item, clause)):
                continue
            if item.family == "hand" and arm_items:
                item.fixed = {k: v for k, v in item.fixed.items() if k != "show"}
                if not any(k == "side" for k, _ in item.mods):
                    item.mods += [(k, v) for k, v in arm_items[0].mods if k in ("side", "plural")]
            for entry in _entries(item, Mods.of(item), last_side):
                entries.append((entry, item))
                side = getattr(entry, "side", None)
                if side in ("left", "right"):
                    last_side = side
        if not items and _circling(clause):
            entries.append((Action(kind="walk", direction="circle", angle=_circle_sign(clause) * 360.0, phrase=clause.text), _dummy(clause)))
        out.append(Interpreted(clause.relation, entries, clause.unparsed, clause.repeat, clause.text))
    return out


def _weak_walk_rejected(item: Item, clause: Clause) -> bool:
    """"moves his arms" is not walking: a weak travel verb needs a direction, distance or steps."""
    if item.kind != "walk":
        return False
    m = Mods.of(item)
    dirs = m.dirs + [item.fixed.get("direction", "")]
    travel = any(d in TRAVEL_DIRS for d in dirs) or m.steps or m.distance or m.circle
    arms = any(t.lemma in lx.ARM_WORDS for t in clause.tokens)
    return not travel or arms


def _circling(clause: Clause) -> bool:
    return any(t.lemma in ("circle", "around") for t in clause.tokens) and any(t.lemma in ("circle",) for t in clause.tokens)


def _circle_sign(clause: Clause) -> float:
    words = {t.lemma for t in clause.tokens}
    return -1.0 if words & {"clockwise", "right"} and "counterclockwise" not in words else 1.0


def _dummy(clause: Clause) -> Item:
    return Item(kind="walk", pos=0, words=[], fixed={}, matched=[])


def _phrase(item: Item) -> str:
    return " ".join(item.words)


def _entries(item: Item, m: Mods, last_side: str | None) -> list[Entry]:
    kind = item.kind
    phrase = _phrase(item)
    if kind.startswith("head:"):
        return [_head(kind[5:], item, m, phrase)]
    if kind.startswith("hand:"):
        return _hand(kind[5:], item, m, phrase, last_side)
    resolver = _RESOLVERS.get(kind, _generic)
    actions = resolver(kind, item, m, last_side)
    out: list[Entry] = []
    for a in actions:
        out.append(_with_phrase(a, phrase))
    cue = item.fixed.get("cue")
    if cue and actions:
        side = actions[0].side if actions[0].side in ("left", "right", "both") else "right"
        out.append(HandCue(gesture=cue, side=side, phrase=phrase))
    return out


def _with_phrase(a: Action, phrase: str) -> Action:
    return replace(a, phrase=phrase)


# --- head and hands -------------------------------------------------------------------------------------


def _head(kind: str, item: Item, m: Mods, phrase: str) -> HeadCue:
    direction = item.fixed.get("direction")
    if kind == "look":
        d = m.first_dir("left", "right", "up", "down", "around", "backward", "side")
        if direction is None or (d and direction not in ("around", "back")):
            direction = {"backward": "back", "side": "left"}.get(d or "", d) if d else direction
        direction = direction or "around"
        if "left_and_right" in m.dirs:
            direction = "around"
    elif kind == "tilt":
        direction = m.first_dir("left", "right") or (m.side(None) if m.side(None) in ("left", "right") else None) or "right"
    return HeadCue(kind=kind, direction=direction, count=m.count, phrase=phrase)


def _hand(gesture: str, item: Item, m: Mods, phrase: str, last_side: str | None) -> list[Entry]:
    side = m.side("right", last_side) or "right"
    count = m.count if gesture == "count" else None
    out: list[Entry] = [HandCue(gesture=gesture, side=side, count=count, phrase=phrase)]
    if item.fixed.get("show"):
        out.append(Action(kind="show_hand", side=side, hold=m.hold, phrase=phrase))
    return out


# --- body actions ------------------------------------------------------------------------------------------------


def _travel(kind: str, item: Item, m: Mods, last_side: str | None) -> list[Action]:
    dirs = set(m.dirs) | ({item.fixed["direction"]} if "direction" in item.fixed else set())
    style = item.fixed.get("style") or m.style
    if kind == "walk" and style not in (None, "sneak", "march", "climb"):
        style = None
    common: dict[str, Any] = {"speed": m.speed, "scale": m.scale, "style": style}
    if m.in_place:
        return [Action(kind="step_in_place", style={"jog": "jog", "run": "jog"}.get(kind, style), count=m.steps or m.count, **{k: common[k] for k in ("speed", "scale")})]
    if "back_and_forth" in dirs:
        d = m.distance or 1.4
        return [Action(kind=kind, direction="forward", distance=d, **common), Action(kind=kind, direction="backward", distance=d, **common)]
    if "left_and_right" in dirs:
        d = m.distance or 0.6
        return [Action(kind="walk", direction="left", distance=d, **common), Action(kind="walk", direction="right", distance=d, **common)]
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
        elif stepping or "side" in dirs or kind == "walk" and item.matched[:1] in (["move"], ["shift"], ["slide"]):
            direction = lr
        elif "diagonal" in dirs or "forward" in dirs:
            direction = f"forward_{lr}"
        else:
            return [Action(kind=kind, direction="curve", angle=sign * abs(m.angle or 90.0), distance=m.distance, steps=steps, **common)]
    elif "side" in dirs:
        direction = "left"
    if stepping and steps is None and m.distance is None and direction in ("forward", "backward"):
        steps = 2
    if kind == "walk" and style is None and dirs & {"up", "down"} and any(w in ("climb", "stair", "ascend", "descend") for w in item.matched):
        common["style"] = "climb"
    return [Action(kind=kind, direction=direction, distance=m.distance, steps=steps, **common)]


def _turn(kind: str, item: Item, m: Mods, last_side: str | None) -> list[Action]:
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
    return [Action(kind="turn", angle=angle, direction="right" if right else "left", speed=m.speed, style=item.fixed.get("style"))]


def _pushed(kind: str, item: Item, m: Mods, last_side: str | None) -> list[Action]:
    opposite = {"forward": "backward", "backward": "forward", "left": "right", "right": "left"}
    if m.source:
        direction = opposite.get(m.source, "backward") if m.source in opposite else "left"
    else:
        direction = m.first_dir("forward", "backward", "left", "right") or ("forward" if kind == "stumble" else "backward")
        if kind == "pushed" and m.side(None) in ("left", "right"):
            direction = m.side(None)
    return [Action(kind=kind, direction=direction, scale=m.scale, distance=m.distance)]


def _jump(kind: str, item: Item, m: Mods, last_side: str | None) -> list[Action]:
    direction = m.first_dir("forward", "backward", "left", "right", "side")
    if direction == "side":
        direction = "left"
    style = item.fixed.get("style") or ("hop" if "one" in m.sides and m.limb == "leg" else None)
    angle = m.angle if m.angle is not None else (360.0 if "around" in m.dirs else None)
    if angle is not None and set(m.dirs) & {"right", "clockwise"} and direction != "right":
        angle = -abs(angle)
    side = m.side(None) if style == "hop" else None
    return [Action(kind="jump", direction=direction, count=m.count, distance=m.distance, angle=angle, speed=m.speed, scale=m.scale, style=style, side=side)]


def _legs(kind: str, item: Item, m: Mods, last_side: str | None) -> list[Action]:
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


def _posture(kind: str, item: Item, m: Mods, last_side: str | None) -> list[Action]:
    if kind in ("squat", "crouch", "sit", "kneel"):
        return [Action(kind=kind, count=m.count, scale=m.scale, hold=m.hold, speed=m.speed, style=item.fixed.get("style"))]
    if kind in ("bend", "lean", "twist", "dodge"):
        direction = m.first_dir("forward", "backward", "left", "right", "down", "side")
        if direction == "down":
            direction, m.scale = "forward", m.scale * 1.1
        if direction == "side":
            direction = "left" if kind == "bend" else direction
        return [Action(kind=kind, direction=direction, count=m.count, scale=m.scale * item.fixed.get("scale", 1.0), hold=m.hold, speed=m.speed)]
    if kind == "bow":
        return [Action(kind="bow", angle=m.angle, scale=m.scale, hold=m.hold, speed=m.speed)]
    return [Action(kind=kind, hold=m.hold, scale=m.scale, speed=m.speed, count=m.count, style=item.fixed.get("style"))]


def _dance(kind: str, item: Item, m: Mods, last_side: str | None) -> list[Action]:
    style = item.fixed.get("style")
    return [Action(kind="dance", style=style, speed=m.speed, scale=m.scale, hold=m.hold)]


def _arms(kind: str, item: Item, m: Mods, last_side: str | None) -> list[Action]:
    default = "both" if kind in BOTH_BY_DEFAULT else "right"
    side = m.side(None, last_side) or (last_side if default == "right" and last_side else default)
    common: dict[str, Any] = {"speed": m.speed, "scale": m.scale, "hold": m.hold, "count": m.count}
    if kind == "spread" and m.first_dir("up", "forward") and not m.first_dir("side"):
        kind = "raise"  # "stretches the arms above the head", "extends the arms forward"
    if kind == "raise":
        direction = item.fixed.get("direction") or m.first_dir("up", "forward", "side", "left_and_right", "down") or "up"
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
        part = next((w for w in item.matched if w in lx.BODY_PARTS), None) or item.fixed.get("target") or m.target or "hips"
        target = lx.TARGET_ALIASES.get(part, part)
        if any(w in ("cover",) for w in item.matched) and target == "eyes":
            target = "face"
        default = "both" if target in BOTH_TARGETS else "right"
        return [Action(kind="hands_on", side=m.side(default, last_side), target=target, **common)]
    if kind == "punch":
        style = item.fixed.get("style") or ("boxing" if any(w in ("boxing", "spar", "kickbox", "kickboxing", "karate") for w in item.matched) else None)
        direction = m.first_dir("forward", "up", "left", "right", "down") or "forward"
        return [Action(kind="punch", side=m.side("right", last_side), direction=direction, style=style, count=m.count, speed=m.speed, scale=m.scale)]
    if kind == "throw":
        direction = m.first_dir("forward", "up", "down", "backward") or "forward"
        return [Action(kind="throw", side=m.side("right", last_side) if side != "both" else "right", direction=direction, speed=m.speed)]
    if kind == "swing":
        style = item.fixed.get("style") or next((SPORTS[w] for w in item.matched if w in SPORTS), "golf")
        return [Action(kind="swing", side=side if side in ("left", "right") else "right", style=style, speed=m.speed)]
    if kind == "play":
        style = next((INSTRUMENTS[w] for w in item.matched if w in INSTRUMENTS), None) or item.fixed.get("style") or "guitar"
        return [Action(kind="play", side=m.side(None, last_side), style=style, count=m.count, speed=m.speed, hold=m.hold)]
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


def _generic(kind: str, item: Item, m: Mods, last_side: str | None) -> list[Action]:
    return [Action(kind=kind, side=m.side(None, last_side), count=m.count, speed=m.speed, scale=m.scale, hold=m.hold)]


_RESOLVERS = {
    **dict.fromkeys(("walk", "jog", "run"), _travel),
    "turn": _turn,
    "pushed": _pushed,
    "stumble": _pushed,
    "jump": _jump,
    "dance": _dance,
    **dict.fromkeys(("kick", "lift_leg", "lunge", "step_in_place", "stomp"), _legs),
    **dict.fromkeys(("squat", "crouch", "sit", "kneel", "bend", "lean", "twist", "dodge", "bow", "rise", "sway", "stand", "balance"), _posture),
    **{k: _arms for k, fam in lx.FAMILY.items() if fam == "arms"},
}
