"""A plan a language model wrote in the composer's vocabulary (``vocabulary.py``): validated, then
resolved into the same untimed entries the parser's phrases give, so that scheduling and synthesis
are the composer's own.

A step names a kind and the fields that kind reads; a kind, direction, style or target outside the
vocabulary is a validation error (the model is asked once more), a field the kind does not read is
left out with a note. Phrases the model says it cannot do become "not done" notes, as offline.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from harmon.motion.generators.composer.clauses import Item
from harmon.motion.generators.composer.interpret import Interpreted, _entries
from harmon.motion.generators.composer.kinds import kind_of
from harmon.motion.generators.composer.params import Params
from harmon.motion.generators.composer.plan import Reading
from harmon.motion.generators.composer.vocabulary import TARGETS, vocabulary

MODIFIERS = ("side", "direction", "count", "steps", "distance", "size", "angle", "speed", "scale", "hold", "target")


class PlanStep(BaseModel):
    """One step of a model's plan."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    phrase: str = Field(min_length=1)
    kind: str
    with_previous: bool = False
    side: Literal["left", "right", "both"] | None = None
    direction: str | None = None
    count: float | None = Field(default=None, ge=1)
    steps: int | None = Field(default=None, ge=1)
    distance: float | None = Field(default=None, gt=0)  # [m] on the robot
    size: float | None = Field(default=None, gt=0)  # [m] on the robot
    angle: float | None = None  # [deg]
    speed: float | None = Field(default=None, ge=0.4, le=2.5)
    scale: float | None = Field(default=None, ge=0.4, le=2.0)
    hold: float | None = Field(default=None, gt=0)  # [s]
    target: str | None = None
    style: str | None = None

    @model_validator(mode="after")
    def _in_the_vocabulary(self) -> PlanStep:
        words = vocabulary().get(self.kind)
        if words is None:
            raise ValueError(f"unknown kind {self.kind!r}; the kinds are those of the vocabulary table")
        if self.direction is not None and self.direction not in words.directions:
            valid = ", ".join(words.directions) or "none"
            raise ValueError(f"{self.kind} has no direction {self.direction!r} (valid: {valid})")
        if self.style is not None and self.style not in words.styles:
            raise ValueError(f"{self.kind} has no style {self.style!r} (valid: {', '.join(words.styles) or 'none'})")
        if self.target is not None and self.target not in TARGETS:
            raise ValueError(f"unknown target {self.target!r} (valid: {', '.join(TARGETS)})")
        return self

    def unread(self) -> list[str]:
        """The fields given that the kind does not read."""
        fields = vocabulary()[self.kind].fields
        return [name for name in MODIFIERS if getattr(self, name) is not None and name not in fields]


class NotDone(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    phrase: str = Field(min_length=1)
    why: str = ""


class ModelPlan(BaseModel):
    """A model's answer: the steps in order and the phrases it could not map."""

    model_config = ConfigDict(extra="ignore", frozen=True)

    steps: list[PlanStep]
    not_done: list[NotDone] = Field(default_factory=list)


def interpreted(answer: ModelPlan, metre: float = 1.0) -> tuple[list[Interpreted], list[str]]:
    """The answer as interpreted clauses (one per step, run with the step before when it says so)
    and the notes of what is not done."""
    out: list[Interpreted] = []
    notes: list[str] = []
    last_side: str | None = None
    for ref, step in enumerate(answer.steps):
        item = _item(step, ref)
        unread = step.unread()
        if unread:
            notes.append(f'not done: {", ".join(unread)} for {step.kind} ("{step.phrase}")')
        entries = [(e, item) for e in _entries(item, Params.of(item).in_body(metre), last_side)]
        sides = [s for e, _ in entries if (s := getattr(e, "side", None)) in ("left", "right")]
        last_side = sides[-1] if sides else last_side
        relation = "sim" if step.with_previous and out else ("first" if not out else "seq")
        reading = Reading(words=step.phrase, kind=step.kind)
        out.append(Interpreted(relation, entries, [], text=step.phrase, readings=[reading], first_ref=ref))
    first = len(answer.steps)
    for k, skipped in enumerate(answer.not_done):
        note = f'not done: "{skipped.phrase}"' + (f" ({skipped.why})" if skipped.why else "")
        notes.append(note)
        out.append(Interpreted("seq", [], [], readings=[Reading(words=skipped.phrase, note=note)], first_ref=first + k))
    return out, notes


def _item(step: PlanStep, ref: int) -> Item:
    """The step as a recognised phrase with its modifiers (the fields its kind reads)."""
    kind = kind_of(step.kind)
    fields = vocabulary()[step.kind].fields
    mods: list[tuple[str, Any]] = [(name, getattr(step, name)) for name in MODIFIERS if name in fields]
    mods = [(k, v) for k, v in mods if v is not None]
    if step.count is not None and "count" in fields:
        mods = [(k, v) for k, v in mods if k != "count"] + [("count", int(round(step.count))), ("times", step.count)]
    fixed: dict[str, Any] = {"style": step.style} if step.style else {}
    return Item(
        kind=kind.name,
        family=kind.family,
        pos=0,
        words=step.phrase.split(),
        fixed=fixed,
        matched=[],
        mods=mods,
        ref=ref,
    )
