"""Fingers of a hand: their roles, their joints, which way each closes, the thumb's rotation.

- fingers: every chain of movable joints starting below the palm. Its role comes from a name word
  (thumb, index, middle, ring, pinky or little); without one, the chain farthest from the others
  is the thumb and the rest are index, middle, ... in order of distance from it (a guess).
- curl joints: the chain's actuated joints turning about the same axis as its last joint (at the
  zero pose); another joint first on the thumb turns it across the palm (the thumb rotation), on
  another finger it spreads the finger and is left out (it stays at zero).
- closing direction: the sign of the joint limit farther from zero (fingers are straight at zero
  and bend one way); for a joint whose limits are symmetric, the sign whose fingertip motion agrees
  with the hand's other fingers closing (a guess). The curl range runs from zero (clipped into the
  limits) to that limit.
- thumb rotation "inward": the limit that brings the thumb tip toward where the fingers close.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from harmon.robots.infer.kinematics import Kinematics

ROLE_WORDS = {
    "thumb": ("thumb",),
    "index": ("index",),
    "middle": ("middle",),
    "ring": ("ring",),
    "pinky": ("pinky", "little", "small"),
}
ROLES = tuple(ROLE_WORDS)
SYMMETRIC = 0.1  # limits whose magnitudes differ by less than this share do not tell the closing side
PROBE = 0.1  # [rad] turn used to see where a fingertip goes


@dataclass
class FingerDraft:
    role: str
    joints: list[dict] = field(default_factory=list)  # {"joint", "close", "curl"} per curl joint
    spread: list[str] = field(default_factory=list)  # joints left out (they spread the finger)


@dataclass
class HandDraft:
    fingers: dict[str, FingerDraft]
    thumb_rotation: dict | None  # {"joint", "inward", "outward"}
    guesses: dict[str, str] = field(default_factory=dict)  # "fingers.index" / "thumb_rotation" -> why
    notes: list[str] = field(default_factory=list)


def _chains(kin: Kinematics, palm: str, joints: tuple[str, ...]) -> list[list[str]]:
    """Movable-joint chains (top first) of a hand, one per finger."""
    tree = kin.tree
    tops = [j for j in joints if not any(a in joints for a in tree.ancestors(tree.joint_parent[j]))]
    out = []
    for top in tops:
        chain = [top]
        below = [j for j in joints if j != top and top in tree.ancestors(tree.joint_child[j])]
        chain += sorted(below, key=lambda j: len(tree.ancestors(tree.joint_child[j])))
        out.append(chain)
    return out


def _tip(kin: Kinematics, chain: list[str]) -> str:
    """The deepest link below a finger chain."""
    return max(kin.tree.subtree(kin.tree.joint_child[chain[0]]), key=lambda lk: len(kin.tree.path_links(lk)))


def _roles(kin: Kinematics, chains: list[list[str]]) -> tuple[dict[str, list[str]], str | None]:
    named: dict[str, list[str]] = {}
    for chain in chains:
        words = [r for r, ws in ROLE_WORDS.items() if any(w in chain[0].lower() for w in ws)]
        if len(words) == 1 and words[0] not in named:
            named[words[0]] = chain
    if len(named) == len(chains):
        return named, None
    bases = np.array([kin.joint_pos(c[0]) for c in chains])
    spread = [np.mean(np.linalg.norm(bases - b, axis=1)) for b in bases]
    order = np.argsort(spread)[::-1]
    thumb = bases[order[0]]
    rest = sorted(order[1:], key=lambda i: np.linalg.norm(bases[i] - thumb))
    out = {"thumb": chains[order[0]]} | {ROLES[1 + k]: chains[i] for k, i in enumerate(rest[: len(ROLES) - 1])}
    return out, "finger names carry no role word: the thumb is the finger apart from the others, then by distance"


def _tip_motion(kin: Kinematics, joint: str, tip: str, sign: float) -> np.ndarray:
    """(3,) [m] where the fingertip moves when ``joint`` turns by ``sign * PROBE`` from zero."""
    lo, hi = kin.limits(joint)
    angle = float(np.clip(sign * PROBE, lo, hi))
    moved = kin.placements(kin.configuration({joint: angle}))
    return kin.frame_pos(tip, moved) - kin.frame_pos(tip)


def _read_finger(
    kin: Kinematics,
    hand: HandDraft,
    role: str,
    chain: list[str],
    undecided: list[tuple[FingerDraft, str, str]],
    closing: list[np.ndarray],
) -> FingerDraft:
    """Finger ``role`` of ``chain``: its closing joints with their sign (those with symmetric limits go to
    ``undecided``), its spreading joints, the thumb's rotation joint (into ``hand``); each decided
    closing joint of a non-thumb finger adds its fingertip motion to ``closing``."""
    finger = FingerDraft(role)
    tip = _tip(kin, chain)
    axis = kin.joint_axis(chain[-1])
    for k, joint in enumerate(chain):
        if abs(float(np.dot(kin.joint_axis(joint), axis))) < 0.8:
            if role == "thumb" and k == 0:
                lo, hi = kin.limits(joint)
                hand.thumb_rotation = {"joint": joint, "lo": lo, "hi": hi, "tip": tip}
            else:
                finger.spread.append(joint)
            continue
        lo, hi = kin.limits(joint)
        if abs(abs(hi) - abs(lo)) <= SYMMETRIC * max(abs(hi), abs(lo)):
            undecided.append((finger, joint, tip))
            finger.joints.append({"joint": joint})
            continue
        close = 1 if abs(hi) > abs(lo) else -1
        finger.joints.append({"joint": joint, "close": close})
        if role != "thumb":
            closing.append(_tip_motion(kin, joint, tip, close))
    return finger


def _curl_ranges(kin: Kinematics, hand: HandDraft) -> None:
    """Each finger joint's curl range (open, closed) in the closing direction, in place."""
    for finger in hand.fingers.values():
        for entry in finger.joints:
            lo, hi = kin.limits(entry["joint"])
            far = hi if entry["close"] > 0 else lo
            entry["curl"] = [
                round(entry["close"] * float(np.clip(0.0, lo, hi)), 4) + 0.0,
                round(entry["close"] * far, 4),
            ]
        if finger.spread:
            hand.notes.append(f"{finger.role}: {', '.join(finger.spread)} spread(s) the finger and is left at zero")


def _thumb_rotation(kin: Kinematics, hand: HandDraft, inward: np.ndarray | None) -> None:
    """The thumb rotation's inward end: the limit that swings the tip where the fingers close, in place."""
    if hand.thumb_rotation is None:
        return
    turn = hand.thumb_rotation
    ends = [turn["lo"], turn["hi"]]
    reach = [
        float(np.dot(_tip_motion(kin, turn["joint"], turn["tip"], np.sign(e) or 1.0), inward))
        if inward is not None
        else 0.0
        for e in ends
    ]
    pick = ends[int(np.argmax(reach))] if inward is not None else max(ends, key=abs)
    if inward is None or abs(abs(ends[0]) - abs(ends[1])) <= SYMMETRIC * max(map(abs, ends)):
        hand.guesses["thumb_rotation"] = "the limit that swings the thumb tip where the fingers close"
    hand.thumb_rotation = {
        "joint": turn["joint"],
        "inward": round(pick, 4),
        "outward": round(float(np.clip(0.0, *ends)), 4),
    }


def read_hand(kin: Kinematics, palm: str, joints: tuple[str, ...]) -> HandDraft:
    """The fingers of the hand whose actuated joints ``joints`` hang below ``palm``."""
    chains = _chains(kin, palm, joints)
    roles, role_guess = _roles(kin, chains)
    hand = HandDraft(fingers={}, thumb_rotation=None)
    if role_guess:
        hand.guesses["fingers"] = role_guess
    undecided: list[tuple[FingerDraft, str, str]] = []
    closing: list[np.ndarray] = []  # fingertip motion of decided closing joints (non-thumb)
    for role in ROLES:
        if role in roles:
            hand.fingers[role] = _read_finger(kin, hand, role, roles[role], undecided, closing)
    inward = np.mean(closing, axis=0) if closing else None
    for finger, joint, tip in undecided:
        positive = _tip_motion(kin, joint, tip, 1.0)
        close = 1 if inward is None or float(np.dot(positive, inward)) >= 0 else -1
        next(j for j in finger.joints if j["joint"] == joint)["close"] = close
        hand.guesses[f"fingers.{finger.role}"] = f"{joint} has symmetric limits: closes the way the other fingers do"
    _curl_ranges(kin, hand)
    hand.fingers = {r: f for r, f in hand.fingers.items() if f.joints}
    _thumb_rotation(kin, hand, inward)
    return hand
