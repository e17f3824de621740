"""The record of one motion kind: the words that name it, how its modifiers resolve into a plan
entry, how it combines with other actions on the timeline, and the behaviour that times and draws it.

Records are written with keyword arguments through one constructor per family (``travel``,
``legs``, ``body``, ``arms``, ``head``, ``hand``), which fills that family's defaults. A new kind
is one record in the module of its family plus its behaviour in ``synth/``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Literal

from harmon.motion.generators.composer.words import BODY_PARTS

if TYPE_CHECKING:
    from harmon.cues import HandCue, HeadCue
    from harmon.motion.generators.composer.clauses import Item
    from harmon.motion.generators.composer.params import Params
    from harmon.motion.generators.composer.plan import Action
    from harmon.motion.generators.composer.synth.behaviour import Behaviour
    from harmon.motion.generators.composer.synth.head import HeadBehaviour

Family = Literal["travel", "legs", "body", "arms", "head", "hand"]
Voice = Literal["active", "passive"]
Resolver = Callable[["Kind", "Item", "Params", "str | None"], "Sequence[Action | HeadCue | HandCue]"]
Accept = Callable[[list[str], list[int]], bool]  # (clause lemmas, matched positions) -> keep the match
VALUE_FIELDS = frozenset({"count", "steps", "distance", "angle", "speed", "scale", "hold", "target"})
TAKES = VALUE_FIELDS | {"style", "source"}
ARM_COMMON = frozenset({"count", "speed", "scale", "hold"})  # what most arm actions take


@dataclass(frozen=True)
class Phrase:
    """Words naming a kind: lemma alternatives per position, "raise|lift arm|hand"; consecutive words
    may be a few words apart ("raises his left arm"); ``@part`` stands for any body part."""

    words: str
    fixed: Mapping[str, Any] = field(default_factory=dict)  # parameters the phrase itself gives
    voice: Voice | None = None  # only in the active or only in the passive voice ("is pushed")

    @cached_property
    def elements(self) -> tuple[frozenset[str], ...]:
        out = []
        for element in self.words.split():
            alternatives = set(element.split("|"))
            if "@part" in alternatives:
                alternatives = (alternatives - {"@part"}) | set(BODY_PARTS)
            out.append(frozenset(alternatives))
        return tuple(out)


def said(words: str, *, voice: Voice | None = None, **fixed: Any) -> Phrase:
    """A phrase with the parameters it fixes: ``said("turn around", direction="around")``."""
    return Phrase(words=words, fixed=MappingProxyType(dict(fixed)), voice=voice)


@dataclass(frozen=True, kw_only=True)
class Kind:
    """Everything the composer knows about one kind of action or cue."""

    name: str  # plan name ("walk", "wave"); cues are "head:<kind>" and "hand:<gesture>"
    family: Family  # travel moves the body over the floor; legs/body act over planted feet; arms move the arms
    phrases: tuple[Phrase, ...] = ()
    behaviour: Behaviour | HeadBehaviour | None = None  # timing and drawing (None: a cue for editing only)
    resolve: Resolver  # a recognised phrase and its modifiers -> plan entries
    # --- sides ---
    sided: bool = False  # the action is done with one limb or both
    side: str | None = None  # the side when none is named: "right", "both" (None: left open)
    keeps_side: bool = False  # with no side named, the arm of the action before goes on
    limbs: int | None = None  # 1: one limb only (a named "both" gives the default side); 2: always both
    side_words: bool = False  # a bare "left"/"right" names its side, not a direction
    limb_words: frozenset[str] = frozenset()  # "arm" / "leg": which limb phrases ("left leg") attach to it
    side_is_direction: bool = False  # a named side is the way the body goes (being pushed)
    # --- parameters ---
    takes: frozenset[str] = frozenset()  # modifiers it keeps (``TAKES``): count, steps, distance, angle, ...
    directions: tuple[str, ...] = ()  # direction words it reads, the first named wins
    direction: str | None = None  # when none is named
    aliases: Mapping[str, tuple[str, float]] = field(default_factory=dict)  # direction -> (read as, size factor)
    style_words: Mapping[str, str] = field(default_factory=dict)  # words of its phrase naming a style
    style: str | None = None  # the style when none is named
    styles: tuple[str, ...] = ()  # the styles it accepts (empty: any)
    # --- on the timeline ---
    path: Literal["gait", "turn"] | None = None  # walking / jogging / running along a path, turning on the spot
    plain_gait: bool = False  # walking: another gait word (jog, run) in the same phrase wins
    in_place: str | None = None  # the style of stepping on the spot in this gait ("jog")
    with_walking: bool = False  # an arm action done while walking ("walks and waves")
    held: bool = False  # a held arm pose: lowering the arms just after it is redundant
    down: bool = False  # a low pose: standing up just after it is redundant
    returns_from: Literal["held", "down"] | None = None  # lowering the arms, standing up
    lifts_arm: bool = False  # raises the arm itself: a lone raise of that arm just before is redundant
    still: bool = False  # standing still: runs beside anything, gives way to any real action
    yields: bool = False  # showing a hand: runs beside anything, gives way to any action of its arm
    calm: bool = False  # the idle motion is calmer while it is on the timeline
    accept: Accept | None = None  # may refuse a match of its phrases in context

    def __post_init__(self) -> None:
        unknown = set(self.takes) - TAKES
        if unknown:
            raise ValueError(f"kind {self.name!r}: unknown modifiers {sorted(unknown)}")

    @property
    def cue(self) -> str:
        """The cue's own name: "nod" of "head:nod"."""
        return self.name.split(":", 1)[-1]


def travel(*, name: str, resolve: Resolver, **fields: Any) -> Kind:
    fields.setdefault("limb_words", frozenset({"leg"}))
    return Kind(name=name, family="travel", resolve=resolve, **fields)


def legs(*, name: str, resolve: Resolver, **fields: Any) -> Kind:
    fields.setdefault("limb_words", frozenset({"leg"}))
    return Kind(name=name, family="legs", resolve=resolve, sided=True, **fields)


def body(*, name: str, resolve: Resolver, **fields: Any) -> Kind:
    return Kind(name=name, family="body", resolve=resolve, limb_words=frozenset({"leg"}), **fields)


def arms(*, name: str, resolve: Resolver, **fields: Any) -> Kind:
    """An arm action: the right arm unless told, the previous action's arm going on, the usual modifiers."""
    fields.setdefault("side", "right")
    fields.setdefault("keeps_side", True)
    fields.setdefault("takes", ARM_COMMON)
    return Kind(name=name, family="arms", resolve=resolve, sided=True, limb_words=frozenset({"arm"}), **fields)


def head(*, name: str, resolve: Resolver, **fields: Any) -> Kind:
    return Kind(name=f"head:{name}", family="head", resolve=resolve, **fields)


def hand(*, name: str, resolve: Resolver, **fields: Any) -> Kind:
    return Kind(
        name=f"hand:{name}",
        family="hand",
        resolve=resolve,
        sided=True,
        side="right",
        side_words=True,
        limb_words=frozenset({"arm"}),
        **fields,
    )
