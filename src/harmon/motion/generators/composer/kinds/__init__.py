"""Every kind the composer knows, one record each (see ``record.py``), and the phrases in matching order."""

from __future__ import annotations

from functools import lru_cache
from types import ModuleType

from harmon.cues import HeadCue
from harmon.errors import UnknownNameError
from harmon.motion.generators.composer.kinds import activities, body, cues, gestures, travel
from harmon.motion.generators.composer.kinds.record import Family, Kind, Phrase
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.behaviour import Behaviour
from harmon.motion.generators.composer.synth.head import HeadBehaviour

__all__ = [
    "KINDS",
    "Family",
    "Kind",
    "Phrase",
    "behaviour",
    "head_behaviour",
    "kind_of",
    "phrases_for",
    "phrases_in_order",
]


def _index(*modules: ModuleType) -> dict[str, Kind]:
    """Every record written in ``modules`` (in the order written): writing a record is registering it."""
    out: dict[str, Kind] = {}
    for module in modules:
        for kind in vars(module).values():
            if not isinstance(kind, Kind):
                continue
            if kind.name in out:
                raise ValueError(f"two records for the kind {kind.name!r}")
            out[kind.name] = kind
    return out


KINDS: dict[str, Kind] = _index(cues, travel, body, gestures, activities)


def kind_of(name: str) -> Kind:
    """The record of ``name`` ("walk", "head:nod", "hand:fist")."""
    try:
        return KINDS[name]
    except KeyError:
        raise UnknownNameError("motion kind", name, KINDS) from None


def behaviour(a: Action) -> Behaviour:
    """How an action is timed and drawn: its kind's behaviour."""
    found = kind_of(a.kind).behaviour
    if not isinstance(found, Behaviour):
        raise UnknownNameError(
            "action kind", a.kind, [n for n, k in KINDS.items() if isinstance(k.behaviour, Behaviour)]
        )
    return found


def head_behaviour(c: HeadCue) -> HeadBehaviour:
    """How a head cue is timed and shown."""
    found = kind_of(f"head:{c.kind}").behaviour
    if not isinstance(found, HeadBehaviour):
        raise UnknownNameError("head cue", c.kind, [k.cue for k in KINDS.values() if k.family == "head"])
    return found


@lru_cache(maxsize=1)
def phrases_in_order() -> tuple[tuple[Kind, Phrase], ...]:
    """Every phrase with its kind, longest first (a longer phrase is tried first), then in record order."""
    pairs = [(kind, phrase) for kind in KINDS.values() for phrase in kind.phrases]
    return tuple(sorted(pairs, key=lambda pair: -len(pair[1].elements)))


@lru_cache(maxsize=1)
def _first_words() -> dict[str, tuple[int, ...]]:
    index: dict[str, list[int]] = {}
    for n, (_, phrase) in enumerate(phrases_in_order()):
        for word in phrase.elements[0]:
            index.setdefault(word, []).append(n)
    return {word: tuple(found) for word, found in index.items()}


def phrases_for(lemmas: set[str]) -> list[tuple[Kind, Phrase]]:
    """The phrases all of whose words occur among ``lemmas``, in matching order."""
    pairs = phrases_in_order()
    found = sorted({n for word in lemmas for n in _first_words().get(word, ())})
    return [pairs[n] for n in found if all(element & lemmas for element in pairs[n][1].elements)]
