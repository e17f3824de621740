"""Timing: how long each block takes, and fitting the whole timeline to a requested duration
(extending repeatable actions, slowing, idle padding, or trimming) or to the limits (``limits.py``)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import TypeVar

from harmon.cues import HandCue, HeadCue
from harmon.motion.generators.composer.accounting import account, readings_of
from harmon.motion.generators.composer.blocks import Block, blocks_of, natural
from harmon.motion.generators.composer.clauses import Item
from harmon.motion.generators.composer.interpret import Entry, Interpreted
from harmon.motion.generators.composer.kinds import behaviour, head_behaviour, kind_of
from harmon.motion.generators.composer.limits import MAX_DURATION, MAX_IN_A_ROW, Caps
from harmon.motion.generators.composer.plan import Action, MotionPlan
from harmon.motion.generators.composer.returns import resolve_returns

E = TypeVar("E", Action, HeadCue, HandCue)
LEAD_IN = 0.35  # [s] standing before the first action (room for anticipation)
TAIL = 0.5  # [s] settling after the last one
GAP = 0.1  # [s] between consecutive blocks
IDLE_LENGTH = 4.0  # [s] of a motion with nothing understood
MAX_STRETCH = 4.0  # a repeatable block may grow to this many times its natural length
MAX_SLOW = 1.3  # other blocks may be slowed by this factor
MIN_SQUEEZE = 0.6  # or sped up to this factor


def schedule(text: str, clauses: list[Interpreted], duration: float | None, caps: Caps | None = None) -> MotionPlan:
    """The timed plan: natural length (at most ``MAX_DURATION``), or fitted to ``duration`` [s]."""
    caps = caps if caps is not None else Caps()
    unparsed = tuple(p for c in clauses for p in c.unparsed)
    readings = readings_of([r for c in clauses for r in c.readings], unparsed)
    for note in (n for c in clauses for n in c.notes):
        caps.note(note)
    blocks = resolve_returns(_repeated(blocks_of([_capped(c, caps) for c in clauses]), caps), caps)
    if not blocks:
        return account(_idle(text, duration, unparsed, caps), readings, caps)
    for b in blocks:
        b.length = b.natural()
    if duration is None:
        blocks, duration = _within_length(blocks, caps)
    lead, tail, fit = LEAD_IN, TAIL, "natural"
    if duration is not None:
        lead, tail, fit = _fit(blocks, duration)
    actions, heads, hands = _place(blocks, lead)
    end = lead + sum(b.length for b in blocks) + GAP * (len(blocks) - 1) + tail
    total = duration if duration is not None else end
    if fit == "trimmed":
        actions, heads, hands = (
            _trimmed(actions, total, caps),
            _trimmed(heads, total, caps),
            _trimmed(hands, total, caps),
        )
    if all(kind_of(a.kind).yields for a in actions) and (heads or hands):
        caps.note("the body stands while the head and hands act")
    plan = MotionPlan(
        text=text,
        duration=float(total) if duration is not None else round(float(total), 4),
        actions=tuple(actions),
        head=tuple(heads),
        hands=tuple(hands),
        unparsed=unparsed,
        fit=fit,
        notes=tuple(caps.notes),
    )
    return account(plan, readings, caps)


def _trimmed(entries: list[E], total: float, caps: Caps) -> list[E]:
    """The entries that start before the end of a motion of ``total`` [s], cut at it."""
    kept = [replace(e, end=min(e.end, total)) for e in entries if e.start < total - 0.2]
    cut = [e for e in entries if e.start >= total - 0.2]
    if cut:
        caps.note(f"not done: {_what_of(cut)} (no time left for it in the {total:g} s asked)")
        caps.explain([r for e in cut for r in e.refs], "not done: no time left for it in the duration asked")
    return kept


def _idle(text: str, duration: float | None, unparsed: tuple[str, ...], caps: Caps) -> MotionPlan:
    """Nothing understood: a natural idle stance, and the words not understood (all of them if no
    clause pointed at any)."""
    length = duration if duration is not None else IDLE_LENGTH
    if not unparsed and text.strip():
        unparsed = (" ".join(text.split()),)
    caps.note("nothing in the description was understood; the motion is a natural idle stance")
    return MotionPlan(
        text=text,
        duration=length,
        actions=(Action(kind="idle", start=0.0, end=length, phrase=""),),
        unparsed=unparsed,
        idle=True,
        notes=tuple(caps.notes),
    )


def _capped(clause: Interpreted, caps: Caps) -> Interpreted:
    """The clause with every entry within the limits of one action."""
    entries: list[tuple[Entry, Item]] = []
    for entry, item in clause.entries:
        capped: Entry = (
            caps.action(entry, turning=kind_of(entry.kind).family == "travel")
            if isinstance(entry, Action)
            else caps.cue(entry)
        )
        entries.append((capped, item))
    return replace(clause, entries=entries)


def _repeated(blocks: list[Block], caps: Caps) -> list[Block]:
    """At most ``MAX_IN_A_ROW`` of the same block in a row ("waves and then waves and then ...")."""
    out: list[Block] = []
    run = 0
    for k, block in enumerate(blocks):
        same = bool(out) and _same(block, blocks[k - 1])
        run = run + 1 if same else 1
        if run <= MAX_IN_A_ROW:
            out.append(block)
        else:
            caps.explain(_refs(block), f"the same action said more than {MAX_IN_A_ROW} times in a row")
        if run > MAX_IN_A_ROW and (k + 1 == len(blocks) or not _same(blocks[k + 1], block)):
            caps.in_a_row(run, _what(block))
    return out


def _same(a: Block, b: Block) -> bool:
    """The same entries (whichever phrase each came from)."""

    def plain(block: Block) -> tuple[Entry, ...]:
        return tuple(replace(e, refs=()) for e in _entries(block))

    return plain(a) == plain(b)


def _entries(block: Block) -> list[Entry]:
    return [*block.body, *block.head, *block.hands]


def _refs(block: Block) -> list[int]:
    return [r for e in _entries(block) for r in e.refs]


def _what(block: Block) -> str:
    return _what_of(_entries(block))


def _what_of(entries: Sequence[Entry]) -> str:
    phrases = list(dict.fromkeys(e.phrase for e in entries if e.phrase))
    return ", ".join(f'"{p}"' for p in phrases) if phrases else "an action"


def _within_length(blocks: list[Block], caps: Caps) -> tuple[list[Block], float | None]:
    """The leading blocks that fit in ``MAX_DURATION`` at their natural length (at least one, then
    fitted to it); ``None`` for the duration when everything fits."""
    natural = LEAD_IN + sum(b.length for b in blocks) + GAP * (len(blocks) - 1) + TAIL
    if natural <= MAX_DURATION:
        return blocks, None
    kept, used = 0, LEAD_IN + TAIL
    while kept < len(blocks) and used + blocks[kept].length + (GAP if kept else 0.0) <= MAX_DURATION:
        used += blocks[kept].length + (GAP if kept else 0.0)
        kept += 1
    caps.length(natural, max(kept, 1), len(blocks))
    for block in blocks[max(kept, 1) :]:
        caps.explain(_refs(block), f"past the {MAX_DURATION:g} s a motion lasts at most")
    if kept == 0:
        return blocks[:1], MAX_DURATION
    return blocks[:kept], None


def _fit(blocks: list[Block], duration: float) -> tuple[float, float, str]:
    """Adjust block lengths in place for a total of ``duration``; returns (lead, tail, how)."""
    gaps = GAP * (len(blocks) - 1)
    natural = [b.length for b in blocks]
    room = duration - LEAD_IN - TAIL - gaps
    have = sum(natural)
    if room >= have:
        extra = room - have
        flex = [k for k, b in enumerate(blocks) if b.flexible()]
        fit = "natural"
        if flex and extra > 0.05:
            cap = sum(natural[k] * (MAX_STRETCH - 1.0) for k in flex)
            use = min(extra, cap)
            for k in flex:
                blocks[k].length += use * natural[k] / sum(natural[j] for j in flex)
            extra -= use
            fit = "stretched"
        if extra > 0.05:
            rigid = [k for k in range(len(blocks)) if k not in flex]
            slow = min(extra, sum(natural[k] * (MAX_SLOW - 1.0) for k in rigid)) if rigid else 0.0
            for k in rigid:
                blocks[k].length += slow * natural[k] / sum(natural[j] for j in rigid)
            extra -= slow
            if extra > 0.05:
                fit = "padded"
        lead = LEAD_IN + min(0.5, 0.3 * max(extra, 0.0))
        return lead, duration - lead - gaps - sum(b.length for b in blocks), fit
    lead, tail = max(0.1, min(LEAD_IN, 0.08 * duration)), max(0.15, min(TAIL, 0.1 * duration))
    room = duration - lead - tail - gaps
    floor = [max(behaviour(a).min_duration for a in b.body) if b.body else 0.6 for b in blocks]
    squeeze = [max(f, MIN_SQUEEZE * n) for f, n in zip(floor, natural, strict=True)]
    if sum(squeeze) <= room:
        share = (room - sum(squeeze)) / max(sum(natural) - sum(squeeze), 1e-9)
        for b, s, n in zip(blocks, squeeze, natural, strict=True):
            b.length = s + share * (n - s)
        return lead, duration - lead - gaps - sum(b.length for b in blocks), "compressed"
    for b, s in zip(blocks, squeeze, strict=True):
        b.length = s
    return lead, tail, "trimmed"


def _place(blocks: list[Block], lead: float) -> tuple[list[Action], list[HeadCue], list[HandCue]]:
    actions: list[Action] = []
    heads: list[HeadCue] = []
    hands: list[HandCue] = []
    t = lead
    for b in blocks:
        windows: dict[str, tuple[float, float]] = {}
        for track, a in enumerate(b.body):
            beh = behaviour(a)
            nat = natural(a)
            if beh.flexible(a) or nat >= b.length - 0.05 or len(b.body) == 1:
                start, span = t, b.length
            else:
                start, span = t + min(0.3, 0.5 * (b.length - nat)), nat
            placed = replace(a, start=round(start, 4), end=round(start + span, 4), track=track)
            placed = beh.resolve(placed, span)
            actions.append(replace(placed, start=round(placed.start, 4), end=round(placed.end, 4)))
            windows.setdefault(a.phrase, (start, start + span))
        for c in b.head:
            hb = head_behaviour(c)
            nat = hb.natural(c)
            if not b.body:
                start, end = t, t + b.length
            elif hb.period is None:  # a held look or tilt lasts as long as the block
                start, end = t + 0.2, t + max(nat, b.length - 0.2)
            else:
                start, end = t + 0.2, t + 0.2 + min(nat, b.length)
            heads.append(hb.resolve(c, round(start, 4), round(end, 4)))
        seen = set()
        for h in b.hands:
            key = (h.gesture, h.side)
            if key in seen:
                continue
            seen.add(key)
            start, end = windows.get(h.phrase, (t, t + b.length))
            hands.append(replace(h, start=round(start + 0.25, 4), end=round(max(start + 0.5, end - 0.25), 4)))
        t += b.length + GAP
    return actions, heads, hands
