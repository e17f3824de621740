"""The body's own contacts a plan asks for: clapping hands, a hand on the hips or the face, folded arms.

Each becomes a ``ContactCue`` over the action's interval, naming robot body parts
(``harmon.robots.parts``), so that the retargeter lets that pair touch and the collision check does
not count it.
"""

from __future__ import annotations

from collections.abc import Iterable

from harmon.cues import ContactCue
from harmon.motion.generators.composer.plan import Action

# hands_on target -> the body parts a hand there touches
TARGET_PARTS: dict[str, tuple[str, ...]] = {
    **{w: ("head",) for w in "head face mouth ear eye eyes forehead chin nose cheek temple hair head_top brow".split()},
    **{w: ("torso",) for w in "chest heart breast shoulder neck throat".split()},
    **{w: ("torso", "pelvis") for w in "belly stomach".split()},
    **{w: ("pelvis",) for w in "hips hip waist".split()},
}
LEG_TARGETS = frozenset({"knee", "knees", "thigh"})
HIP_TARGETS = frozenset({"hips", "hip", "waist"})  # a hand on the hip rests on the top of the thigh too
CROSSED = (
    ("left_arm", "right_arm"),
    ("left_hand", "right_arm"),
    ("left_arm", "right_hand"),
    ("left_hand", "right_hand"),
    ("left_arm", "torso"),
    ("right_arm", "torso"),
    ("left_hand", "torso"),
    ("right_hand", "torso"),
)


def _sides(action: Action) -> tuple[str, ...]:
    if action.side == "both":
        return ("left", "right")
    return (action.side,) if action.side in ("left", "right") else ()


def _pairs(action: Action) -> Iterable[tuple[str, str]]:
    if action.kind == "clap":
        yield ("left_hand", "right_hand")
    elif action.kind == "cross_arms":
        yield from CROSSED
    elif action.kind == "hands_on" and action.target:
        for side in _sides(action):
            parts = (f"{side}_leg",) if action.target in LEG_TARGETS else TARGET_PARTS.get(action.target, ())
            if action.target in HIP_TARGETS:
                parts = (*parts, f"{side}_leg")
            for part in parts:
                yield (f"{side}_hand", part)
        if action.side == "both" and action.target in TARGET_PARTS and "head" in TARGET_PARTS[action.target]:
            yield ("left_hand", "right_hand")  # both hands over the face meet in front of it


def contact_cues(actions: Iterable[Action]) -> tuple[ContactCue, ...]:
    """The contacts of every action that brings two body parts together."""
    return tuple(
        ContactCue(parts=pair, start=a.start, end=a.end, phrase=a.phrase) for a in actions for pair in _pairs(a)
    )


__all__ = ["contact_cues"]
