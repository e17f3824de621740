"""Which entries run together: blocks of actions and cues on one sequential timeline, the rules that
join a clause to the one before (walking and waving at once), keep one path per block, and drop
what is redundant (lowering the arms after a held pose, standing up after a squat)."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from harmon.cues import HandCue, HeadCue
from harmon.motion.generators.composer.interpret import Entry, Interpreted
from harmon.motion.generators.composer.kinds import Kind, behaviour, head_behaviour, kind_of
from harmon.motion.generators.composer.plan import Action

HAND_HOLD = 2.2  # [s] natural length of a finger gesture on its own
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
        curved = replace(walks[0], direction="curve", angle=turns[0].angle, refs=walks[0].refs + turns[0].refs)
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
            kept = [a for a in block.body if not kind_of(a.kind).still] or block.body[:1]
            busy = {s for a in kept if _holds_arm(a) for s in _sides(a)}
            kept = [a for a in kept if not kind_of(a.kind).yields or not set(_sides(a)) & busy]
            block.body = _absorbing(kept, [a for a in block.body if a not in kept])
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
            prev.body, block.body = _absorbing(prev.body, block.body), []
    lifting = [a for a in block.body if kind_of(a.kind).lifts_arm]
    if lifting and len(prev.body) == 1:
        raised = prev.body[0]
        if raised.kind == RAISE_KIND and raised.direction in (None, "up") and raised.side == lifting[0].side:
            block.body, prev.body = _absorbing(block.body, prev.body), []
    if any(kind_of(a.kind).path == "turn" and abs(a.angle or 0.0) >= 135.0 for a in prev.body):
        block.body = [
            replace(a, direction="forward") if kind_of(a.kind).path == "gait" and a.direction == "backward" else a
            for a in block.body
        ]


def _absorbing(kept: list[Action], dropped: list[Action]) -> list[Action]:
    """``kept`` realising the phrases of ``dropped`` too (a return that is part of a held pose, standing
    still beside a real action): the first kept action takes their ``refs``."""
    refs = tuple(r for a in dropped for r in a.refs)
    if not kept or not refs:
        return kept
    return [replace(kept[0], refs=kept[0].refs + refs), *kept[1:]]


def _sides(a: Action) -> tuple[str, ...]:
    return ("left", "right") if a.side in (None, "both") else (a.side,)
