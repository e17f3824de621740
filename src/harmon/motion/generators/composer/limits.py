"""The limits a description cannot go past, and the one-line note said for each cap that applies.

A motion lasts at most ``MAX_DURATION``; one action travels at most ``MAX_DISTANCE`` or
``MAX_STEPS``, turns at most ``MAX_TURN``, holds at most ``MAX_HOLD`` and repeats at most
``MAX_REPEATS`` times; the same action said again and again is done at most ``MAX_IN_A_ROW`` times
in a row; only the first ``MAX_TEXT`` characters of a description are read. What is capped is done at the
limit, and said in ``MotionPlan.notes``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from harmon.cues import HandCue, HeadCue
from harmon.motion.generators.base import MAX_DURATION
from harmon.motion.generators.composer.plan import Action

MAX_TEXT = 1000  # characters of a description read
MAX_DISTANCE = 30.0  # [m] travelled by one action
MAX_STEPS = 50  # steps of one action
MAX_TURN = 1440.0  # [deg] turned by one action: four full turns
MAX_REPEATS = 10  # repetitions of one action ("waves 10 times")
MAX_IN_A_ROW = 5  # the same action said again and again in a row ("waves and then waves and then ...")
MAX_HOLD = MAX_DURATION  # [s] a pose is held ("for 5 seconds")


def _num(value: float) -> str:
    return f"{value:g}"


@dataclass
class Caps:
    """The notes of the caps applied to one description (each said once)."""

    notes: list[str] = field(default_factory=list)
    explained: dict[int, str] = field(default_factory=dict)  # phrase -> why nothing realises it (said in a note)

    def note(self, line: str) -> None:
        if line not in self.notes:
            self.notes.append(line)

    def explain(self, refs: tuple[int, ...] | list[int], why: str) -> None:
        """Phrases ``refs`` are left out for a reason a note already says."""
        for ref in refs:
            self.explained.setdefault(ref, why)

    def text(self, text: str) -> str:
        """The description up to ``MAX_TEXT`` characters (cut at a word)."""
        if len(text) <= MAX_TEXT:
            return text
        cut = text[:MAX_TEXT]
        cut = cut[: cut.rfind(" ")] if " " in cut[MAX_TEXT // 2 :] else cut
        self.note(f"description cut at {MAX_TEXT} characters (it has {len(text)}); the rest was not read")
        return cut

    def action(self, a: Action, turning: bool) -> Action:
        """``a`` within the limits of one action; ``turning``: its angle turns the body."""
        what = f'"{a.phrase}"' if a.phrase else a.kind
        if a.distance is not None and abs(a.distance) > MAX_DISTANCE:
            self.note(f"distance capped at {_num(MAX_DISTANCE)} m ({_num(abs(a.distance))} m asked): {what}")
            a = replace(a, distance=MAX_DISTANCE if a.distance > 0 else -MAX_DISTANCE)
        if a.steps is not None and a.steps > MAX_STEPS:
            self.note(f"steps capped at {MAX_STEPS} ({a.steps} asked): {what}")
            a = replace(a, steps=MAX_STEPS)
        if turning and a.angle is not None and abs(a.angle) > MAX_TURN:
            self.note(f"turn capped at {_num(MAX_TURN)} degrees ({_num(abs(a.angle))} asked): {what}")
            a = replace(a, angle=MAX_TURN if a.angle > 0 else -MAX_TURN)
        if a.count is not None and a.count > MAX_REPEATS:
            self.note(f"repetitions capped at {MAX_REPEATS} ({a.count} asked): {what}")
            a = replace(a, count=MAX_REPEATS)
        if a.hold is not None and a.hold > MAX_HOLD:
            self.note(f"hold capped at {_num(MAX_HOLD)} s ({_num(a.hold)} s asked): {what}")
            a = replace(a, hold=MAX_HOLD)
        return a

    def cue(self, c: HeadCue | HandCue) -> HeadCue | HandCue:
        if c.count is not None and c.count > MAX_REPEATS:
            what = f'"{c.phrase}"' if c.phrase else "a head or hand cue"
            self.note(f"repetitions capped at {MAX_REPEATS} ({c.count} asked): {what}")
            return replace(c, count=MAX_REPEATS)
        return c

    def in_a_row(self, said: int, what: str) -> None:
        self.note(f"the same action said {said} times in a row is done {MAX_IN_A_ROW} times: {what}")

    def length(self, natural: float, kept: int, total: int) -> None:
        line = f"motion length capped at {_num(MAX_DURATION)} s (the description asks for about {natural:.0f} s)"
        if kept < total:
            line += f": the first {kept} of {total} parts are done"
        self.note(line)
