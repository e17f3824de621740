"""Every phrase of the text accounted for: realised by the plan entries that name it in their ``refs``,
or named in a note that says why not ("not done: ...", "not understood: ...").

Nothing is dropped silently: a phrase no entry realises, and that no stage already explained (a cap,
a repeat over the limit, the way back when already at the start), gets its own note.
"""

from __future__ import annotations

from dataclasses import replace

from harmon.motion.generators.composer.limits import Caps
from harmon.motion.generators.composer.plan import MotionPlan, Reading

NOT_UNDERSTOOD = "not understood"


def readings_of(phrases: list[Reading], unparsed: tuple[str, ...]) -> list[Reading]:
    """The recognised phrases, then the words not understood (each a reading realised by nothing)."""
    return [*phrases, *(Reading(words=words, note=NOT_UNDERSTOOD) for words in unparsed)]


def account(plan: MotionPlan, readings: list[Reading], caps: Caps) -> MotionPlan:
    """``plan`` with its ``reading``: each phrase's note says why nothing realises it, when nothing does."""
    out = []
    for ref, reading in enumerate(readings):
        if reading.note or reading.negated or plan.realising(ref):
            out.append(reading)
            continue
        why = caps.explained.get(ref)
        if why is None:
            why = f'not done: "{reading.words}"'
            caps.note(why)
        out.append(replace(reading, note=why))
    return replace(plan, reading=tuple(out), notes=tuple(caps.notes))
