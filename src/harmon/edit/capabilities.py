"""What a robot's head and hands can do with the editing agents' cues, and how the report says so.

The agents answer in the paper's terms (a head that pitches, yaws and rolls; two five-fingered
hands). A robot without a head (or whose spec sends head cues nowhere), a head without a roll joint,
hands with three fingers or no hands at all make some of that impossible: the cue is then left out
and ``report.json`` says "not possible on this robot", naming what is missing.
"""

from __future__ import annotations

from typing import Any

from harmon.agents.schemas import FINGERS, SIDES, FingerInterval, HeadKeyframe
from harmon.edit.fingers import finger_joints, missing_fingers
from harmon.edit.head import head_mapping
from harmon.robots import RobotModel

NOT_POSSIBLE = "not possible on this robot"
_KEYFRAME_FIELD = {"pitch": "head_pitch", "yaw": "head_yaw", "roll": "head_roll"}


def can_move_head(robot: RobotModel) -> bool:
    """Whether any joint answers head cues (the head, or the waist where the spec says so)."""
    return bool(head_mapping(robot).joints)


def can_move_fingers(robot: RobotModel) -> bool:
    return bool(finger_joints(robot))


def hands_phrase(robot: RobotModel) -> str:
    """The robot's hands for the fingers prompt, e.g. "two five-fingered hands"."""
    roles = [robot.spec.finger_roles(side) for side in SIDES]
    if roles[0] == roles[1] == FINGERS:
        return "two five-fingered hands"
    have = roles[0] if len(roles[0]) >= len(roles[1]) else roles[1]
    missing = [f for f in FINGERS if f not in have]
    return (
        f"two hands with {len(have)} fingers each ({', '.join(have)}); they have no {' or '.join(missing)} "
        "finger, so give 0 for those keys"
    )


def head_report(robot: RobotModel, cue: str, keyframes: list[HeadKeyframe]) -> dict[str, Any]:
    """The edit report's ``head`` section for a head cue ``cue`` and the keyframes answered."""
    mapping = head_mapping(robot)
    if not mapping.joints:
        why = f"{robot.spec.name} has no head joints and its spec does not let the waist carry head cues"
        return {"cue": cue, "status": NOT_POSSIBLE, "reason": why}
    out: dict[str, Any] = {"keyframes": [k.model_dump() for k in keyframes], "carried_by": mapping.carrier}
    asked = [a for a in mapping.missing if any(abs(getattr(k, _KEYFRAME_FIELD[a])) > 1e-9 for k in keyframes)]
    if asked:
        out["not_possible"] = {a: f"{NOT_POSSIBLE}: no {mapping.carrier} joint makes the {a}" for a in asked}
    return out


def finger_report(robot: RobotModel, cue: str, intervals: list[FingerInterval]) -> dict[str, Any]:
    """The edit report's ``fingers`` section: the intervals, and the fingers the robot lacks."""
    if not can_move_fingers(robot):
        return {"cue": cue, "status": NOT_POSSIBLE, "reason": f"{robot.spec.name} has no finger joints in its spec"}
    out: dict[str, Any] = {"intervals": [i.model_dump(mode="json") for i in intervals]}
    missing = missing_fingers(robot)
    bent = [m for m in missing if any(getattr(i, m) > 0 for i in intervals)]
    if missing:
        out["skipped"] = bent
        out["note"] = f"this robot's hands have no {', '.join(missing)}: bends asked of them are skipped"
    return out
