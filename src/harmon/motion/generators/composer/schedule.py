"""Timing: which entries run together (blocks), how long each block takes, and fitting the whole
timeline to a requested duration (extending repeatable actions, slowing, idle padding, or trimming)."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from harmon.motion.generators.composer.interpret import Entry, Interpreted
from harmon.motion.generators.composer.kinds import Kind, kind_of
from harmon.motion.generators.composer.plan import Action, HandCue, HeadCue, MotionPlan
from harmon.motion.generators.composer.synth.behaviour import Behaviour
from harmon.motion.generators.composer.synth.head import HeadBehaviour

LEAD_IN = 0.35  # [s] standing before the first action (room for anticipation)
TAIL = 0.5  # [s] settling after the last one
GAP = 0.1  # [s] between consecutive blocks
HAND_HOLD = 2.2  # [s] natural length of a finger gesture on its own
IDLE_LENGTH = 4.0  # [s] of a motion with nothing understood
MAX_STRETCH = 4.0  # a repeatable block may grow to this many times its natural length
MAX_SLOW = 1.3  # other blocks may be slowed by this factor
MIN_SQUEEZE = 0.6  # or sped up to this factor
RAISE_KIND = "raise"  # a lone raise just before an action that lifts the arm itself is dropped


@dataclass
class Block:
    """Entries that start together."""

    body: list[Action] = field(default_factory=list)
    head: list[HeadCue] = field(default_factory=list)
    hands: list[HandCue] = field(default_factory=list)
    length: float = 0.0  # [s]

    def add(self, entry: Entry) -> None:
        if isinstance(entry, Action):
            self.body.append(entry)
        elif isinstance(entry, HeadCue):
            self.head.append(entry)
        else:
            self.hands.append(entry)

    def merge(self, other: Block) -> None:
        self.body += other.body
        self.head += other.head
        self.hands += other.hands

    @property
    def families(self) -> set[str]:
        return {kind_of(a.kind).family for a in self.body}

    def natural(self) -> float:
        lengths = [natural(a) for a in self.body]
        lengths += [head_behaviour(c).natural(c) for c in self.head]
        if not self.body:
            lengths += [HAND_HOLD for _ in self.hands]
        return max(lengths, default=1.0)

    def flexible(self) -> bool:
        return all(behaviour(a).flexible(a) for a in self.body)


def behaviour(a: Action) -> Behaviour:
    found = kind_of(a.kind).behaviour
    assert isinstance(found, Behaviour), a.kind
    return found


def head_behaviour(c: HeadCue) -> HeadBehaviour:
    found = kind_of(f"head:{c.kind}").behaviour
    assert isinstance(found, HeadBehaviour), c.kind
    return found


def natural(a: Action) -> float:
    """[s] natural duration of an action (at least its kind's shortest)."""
    b = behaviour(a)
    return max(b.natural(a), b.min_duration)


def _kinds(actions: list[Action]) -> list[Kind]:
    return [kind_of(a.kind) for a in actions]


def blocks_of(clauses: list[Interpreted]) -> list[Block]:
    """Group interpreted clauses into blocks on one sequential timeline."""
    blocks: list[Block] = []
    for clause in clauses:
        if not clause.entries:
            if clause.repeat and blocks and blocks[-1].body:
                again = Block()
                again.merge(blocks[-1])
                blocks.append(again)
            continue
        sub = _within(clause)
        first, rest = sub[0], sub[1:]
        if (blocks and clause.relation == "sim") or (
            blocks and clause.relation in ("and", "comma") and _joinable(blocks[-1], first)
        ):
            blocks[-1].merge(first)
        elif blocks and clause.relation == "after":
            blocks[-1:-1] = sub
            continue
        else:
            blocks.append(first)
        blocks += rest
    return _tidy(blocks)


def _within(clause: Interpreted) -> list[Block]:
    out = [Block()]
    for entry, _item in clause.entries:
        cur = out[-1]
        if not isinstance(entry, Action) or not cur.body:
            cur.add(entry)
            continue
        kind = kind_of(entry.kind)
        if kind.yields or kind.still or _compatible(cur.families, kind.family):
            cur.add(entry)
        else:
            nxt = Block()
            nxt.add(entry)
            out.append(nxt)
    return out


def _compatible(families: set[str], fam: str) -> bool:
    return (families <= {"travel"} and fam == "arms") or (families <= {"arms"} and fam == "travel")


def _one_path(block: Block) -> list[Block]:
    """A block can move the body along one path only: walking while turning becomes a curve; a second
    travel action of another kind moves to a block of its own."""
    travel = [a for a in block.body if kind_of(a.kind).family == "travel"]
    if len(travel) < 2:
        return [block]
    walks = [a for a in travel if kind_of(a.kind).path == "gait"]
    turns = [a for a in travel if kind_of(a.kind).path == "turn"]
    if walks and turns and walks[0].direction in (None, "forward"):
        curved = replace(walks[0], direction="curve", angle=turns[0].angle)
        block.body = [curved if a is walks[0] else a for a in block.body if a is not turns[0]]
        return _one_path(block)
    keep = travel[0]
    same = [a for a in travel if a.kind == keep.kind]
    keep = max(same, key=lambda a: sum(v is not None for v in (a.direction, a.angle, a.distance, a.steps, a.count)))
    move = [a for a in travel if a is not keep]
    block.body = [a for a in block.body if a not in move]
    rest = Block(body=[a for a in move if a not in same])
    return [block] + ([rest] if rest.body else [])


def _joinable(prev: Block, new: Block) -> bool:
    if not new.body or not prev.body:
        return True
    if all(k.still for k in _kinds(prev.body)):
        return True
    fam_prev, fam_new = prev.families, new.families
    both = _kinds(prev.body + new.body)
    walkable = all(k.with_walking for k in both if k.family == "arms")
    walking = all(k.path == "gait" for k in both if k.family == "travel")
    crossed = (fam_prev <= {"travel"} and fam_new <= {"arms"}) or (fam_prev <= {"arms"} and fam_new <= {"travel"})
    return crossed and walkable and walking


def _tidy(blocks: list[Block]) -> list[Block]:
    """Drop redundant entries: "stand" beside real actions, "lower" after a held raise, "stand up" after a squat."""
    split: list[Block] = []
    for block in blocks:
        split += _one_path(block)
    out: list[Block] = []
    for block in split:
        if len(block.body) > 1:
            block.body = [a for a in block.body if not kind_of(a.kind).still] or block.body[:1]
            busy = {s for a in block.body if _holds_arm(a) for s in _sides(a)}
            block.body = [a for a in block.body if not kind_of(a.kind).yields or not set(_sides(a)) & busy]
        prev = out[-1] if out else None
        if prev is not None and prev.body:
            _drop_redundant(prev, block)
        if block.body or block.head or block.hands:
            out.append(block)
    out = [b for b in out if b.body or b.head or b.hands]
    return out


def _holds_arm(a: Action) -> bool:
    kind = kind_of(a.kind)
    return kind.family == "arms" and not kind.yields


def _drop_redundant(prev: Block, block: Block) -> None:
    """ "raises the arms and lowers them", "squats and stands up": the return is part of the pose;
    "lifts the left hand and waves": the wave lifts the hand itself; "turns around and walks back":
    back is where the person came from, now ahead."""
    before = _kinds(prev.body)
    for pose in ("held", "down"):
        now = _kinds(block.body)
        if now and all(k.returns_from == pose for k in now) and any(getattr(k, pose) for k in before):
            block.body = []
    lifting = [a for a in block.body if kind_of(a.kind).lifts_arm]
    if lifting and len(prev.body) == 1:
        raised = prev.body[0]
        if raised.kind == RAISE_KIND and raised.direction in (None, "up") and raised.side == lifting[0].side:
            prev.body = []
    if any(kind_of(a.kind).path == "turn" and abs(a.angle or 0.0) >= 135.0 for a in prev.body):
        block.body = [
            replace(a, direction="forward") if kind_of(a.kind).path == "gait" and a.direction == "backward" else a
            for a in block.body
        ]


def _sides(a: Action) -> tuple[str, ...]:
    return ("left", "right") if a.side in (None, "both") else (a.side,)


def schedule(text: str, clauses: list[Interpreted], duration: float | None) -> MotionPlan:
    """The timed plan: natural length, or fitted to ``duration`` [s]."""
    unparsed = tuple(p for c in clauses for p in c.unparsed)
    blocks = blocks_of(clauses)
    if not blocks:
        length = duration if duration is not None else IDLE_LENGTH
        note = "nothing in the description was understood; the motion is a natural idle stance"
        return MotionPlan(
            text=text,
            duration=length,
            actions=(Action(kind="idle", start=0.0, end=length, phrase=""),),
            unparsed=unparsed,
            idle=True,
            notes=(note,),
        )
    for b in blocks:
        b.length = b.natural()
    lead, tail, fit = LEAD_IN, TAIL, "natural"
    if duration is not None:
        lead, tail, fit = _fit(blocks, duration)
    actions, heads, hands = _place(blocks, lead)
    end = lead + sum(b.length for b in blocks) + GAP * (len(blocks) - 1) + tail
    total = duration if duration is not None else end
    if fit == "trimmed":
        actions = [replace(a, end=min(a.end, total)) for a in actions if a.start < total - 0.2]
        heads = [replace(c, end=min(c.end, total)) for c in heads if c.start < total - 0.2]
        hands = [replace(c, end=min(c.end, total)) for c in hands if c.start < total - 0.2]
    notes = ()
    if all(kind_of(a.kind).yields for a in actions) and (heads or hands):
        notes = ("the body stands while the head and hands act",)
    return MotionPlan(
        text=text,
        duration=float(total) if duration is not None else round(float(total), 4),
        actions=tuple(actions),
        head=tuple(heads),
        hands=tuple(hands),
        unparsed=unparsed,
        fit=fit,
        notes=notes,
    )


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
        k = (room - sum(squeeze)) / max(sum(natural) - sum(squeeze), 1e-9)
        for b, s, n in zip(blocks, squeeze, natural, strict=True):
            b.length = s + k * (n - s)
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
        for c in b.hands:
            key = (c.gesture, c.side)
            if key in seen:
                continue
            seen.add(key)
            start, end = windows.get(c.phrase, (t, t + b.length))
            hands.append(replace(c, start=round(start + 0.25, 4), end=round(max(start + 0.5, end - 0.25), 4)))
        t += b.length + GAP
    return actions, heads, hands
