"""Resolving the limb phrases that need more than the record's fields: kicks, lifting a leg, stepping
on the spot, raising or spreading the arms, and hands on a body part."""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

from harmon.motion.generators.composer.kinds.record import ARM_COMMON, Kind, Resolver
from harmon.motion.generators.composer.params import Params
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.resolve import plain, side_of, values_of
from harmon.motion.generators.composer.words import BODY_PARTS, BOTH_HANDS_TARGETS, TARGET_ALIASES

if TYPE_CHECKING:
    from harmon.motion.generators.composer.clauses import Item

OTHER = {"left": "right", "right": "left"}


def kick(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """A kick: "kicks to the left" kicks sideways with the left leg; "kicks up" is a high front kick."""
    side = side_of(kind, item, p, previous)
    direction = p.first_dir("forward", "side", "backward", "left", "right", "up") or "forward"
    scale = p.scale
    if direction in ("left", "right"):
        side, direction = direction, "side"
    if direction == "up":
        direction, scale = "forward", scale * 1.1
    return [Action(kind=kind.name, side=side, direction=direction, count=p.count, speed=p.speed, scale=scale)]


def lift_leg(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """Lifting a knee or a leg; "stands on the left leg" lifts the right one."""
    style = item.fixed.get("style")
    named = next((w for w in item.matched if w in OTHER), None)
    chosen = named or p.side(None, previous)
    if item.fixed.get("stance"):
        lifted = OTHER.get(chosen or "", "left")
    else:
        lifted = chosen if chosen in OTHER else "right"
    d = p.first_dir("side", "backward", "forward", "left", "right")
    if d in ("side", "left", "right") and style != "one_leg":
        style = "side"
    elif d == "backward":
        style = "back"
    return [Action(kind=kind.name, side=lifted, style=style, hold=p.hold, scale=p.scale, speed=p.speed)]


def in_place(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """Stepping, jogging or marching on the spot: "five steps on the spot" counts steps."""
    return [Action(kind=kind.name, style=item.fixed.get("style"), count=p.steps or p.count, speed=p.speed)]


def raise_arms(kind: Kind, item: Item, p: Params, previous: str | None, side: str | None = None) -> list[Action]:
    """Raising an arm up (the default), forward, to the side or low; "left and right" opens both."""
    side = side or side_of(kind, item, p, previous)
    direction = item.fixed.get("direction") or p.first_dir(*kind.directions) or kind.direction
    if direction == "left_and_right":
        direction, side = "side", "both"
    if direction == "side" and p.first_dir("up") and not p.first_dir("side"):
        direction = "up"
    return [Action(kind=kind.name, side=side, direction=direction, **values_of(kind, p))]


def spread_or_raise(raised: Kind) -> Resolver:
    """Spreading the arms, unless they go up or forward ("stretches the arms above the head"): then
    they are ``raised`` (with the spread's sides)."""

    def resolve(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
        if p.first_dir("up", "forward") and not p.first_dir("side"):
            return raise_arms(raised, item, p, previous, side=side_of(kind, item, p, previous))
        return plain(kind, item, p, previous)

    return resolve


def hands_on(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """A hand (both for the hips, the face, the ears ...) on the body part named."""
    part = next((w for w in item.matched if w in BODY_PARTS), None) or item.fixed.get("target") or p.target or "hips"
    target = TARGET_ALIASES.get(part, part)
    if "cover" in item.matched and target == "eyes":
        target = "face"
    default = "both" if target in BOTH_HANDS_TARGETS else "right"
    side = side_of(kind, item, p, previous, default=default)
    values = {name: getattr(p, name) for name in sorted(ARM_COMMON)}
    return [Action(kind=kind.name, side=side, target=target, **values)]


LEAD_HAND = "left"  # a jab is thrown with the lead hand (the left, in the usual stance)
STRIKE_WAYS = {"hook": "across", "uppercut": "up"}  # the way each strike goes when none is named
TWO_HANDED = frozenset({"box", "crate", "basket", "bag", "chair", "table", "bucket", "barrel", "weight", "bar"})


def strike(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """A punch: a jab with the lead hand, a hook swung across the body, an uppercut upward, unless
    the text names the hand or the way."""
    [action] = plain(kind, item, p, previous)
    named = p.side(None, previous)
    side = named or (LEAD_HAND if action.style == "jab" else action.side)
    direction = p.first_dir(*kind.directions) or STRIKE_WAYS.get(action.style or "", action.direction)
    return [replace(action, side=side, direction=direction)]


def pick_up(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """Picking up: both hands for something big (a box, a bag, a chair), one otherwise."""
    default = "both" if set(item.matched) & TWO_HANDED else None
    return [replace(a, side=side_of(kind, item, p, previous, default=default)) for a in plain(kind, item, p, previous)]
