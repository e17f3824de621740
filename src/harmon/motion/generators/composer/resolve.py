"""Recognised phrases to plan actions, reading the kind's record: its side rules, direction words and
defaults, style words, and the modifiers it takes. ``plain`` is the resolution most kinds use."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from harmon.motion.generators.composer.kinds.record import VALUE_FIELDS, Kind
from harmon.motion.generators.composer.params import Params
from harmon.motion.generators.composer.plan import Action

if TYPE_CHECKING:
    from harmon.motion.generators.composer.clauses import Item


def side_of(kind: Kind, item: Item, p: Params, previous: str | None, default: str | None = None) -> str | None:
    """The side an action of ``kind`` uses; ``default`` replaces the record's default side."""
    if not kind.sided:
        return None
    if kind.limbs == 2:
        return "both"
    default = default if default is not None else kind.side
    if kind.family == "arms" and "them" in item.matched:
        p.plural = True  # "takes them up": the arms
    if kind.keeps_side:
        side = (
            p.side(None, previous)
            or ("both" if p.plural else None)
            or (previous if default == "right" and previous else default)
        )
    else:
        side = p.side(default, previous)
    if kind.limbs == 1 and side == "both":
        return default
    return side


def direction_of(kind: Kind, item: Item, p: Params) -> tuple[str | None, float]:
    """The direction named (or fixed by the phrase, or the record's default) and a size factor."""
    direction = p.first_dir(*kind.directions) or item.fixed.get("direction") or kind.direction
    if direction is not None and direction in kind.aliases:
        return kind.aliases[direction]
    return direction, 1.0


def style_of(kind: Kind, item: Item, p: Params) -> str | None:
    """The phrase's style, a style word among its words, a style modifier (when taken), or the default."""
    style = (
        item.fixed.get("style")
        or next((kind.style_words[w] for w in item.matched if w in kind.style_words), None)
        or (p.style if "style" in kind.takes else None)
        or kind.style
    )
    if kind.styles and style not in kind.styles:
        return None
    return style


def values_of(kind: Kind, p: Params) -> dict[str, Any]:
    """The modifiers the record takes, as Action fields."""
    return {name: getattr(p, name) for name in sorted(kind.takes & VALUE_FIELDS)}


def plain(kind: Kind, item: Item, p: Params, previous: str | None) -> list[Action]:
    """One action with the record's side, direction, style and the modifiers it takes."""
    direction, factor = direction_of(kind, item, p)
    values = values_of(kind, p)
    if "scale" in values:
        values["scale"] *= factor
    return [
        Action(
            kind=kind.name,
            side=side_of(kind, item, p, previous),
            direction=direction,
            style=style_of(kind, item, p),
            **values,
        )
    ]
