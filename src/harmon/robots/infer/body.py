"""Joint groups, sides and keypoint links read from a URDF's kinematic tree at its zero pose.

- feet: on each side (+y left) the lowest link; the foot link is the child of the last movable
  joint above it. The pelvis is the deepest link both feet hang from; each leg is the movable
  joints from the pelvis to its foot.
- arms: a movable joint whose axis point is more than 5 cm to the side while its parent link is on
  the midline starts an arm (the hips are legs already). The arm is the chain of movable joints
  below it until the chain branches into several (the palm: everything below is the hand) or ends.
- torso: the deepest link both arms hang from; the waist is every movable joint between the URDF
  root and the torso or the pelvis. Head joints are the other movable joints below the torso.
- elbow and knee: the joint named so, else the chain joint farthest from both chain ends; the hip
  and shoulder centres are the joints before them turning about the lateral and forward axes.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from harmon.robots.infer.kinematics import Kinematics

SIDE_OFFSET = 0.05  # [m] an arm's first joint lies at least this far from the midline
MIDLINE = 0.03  # [m] ... and its parent link within this of it
_SIDE_WORDS = {
    "left": re.compile(r"(^|[^a-z])(l|left)([^a-z]|$)"),
    "right": re.compile(r"(^|[^a-z])(r|right)([^a-z]|$)"),
}


class BodyError(Exception):
    """The URDF does not show the body Harmon needs (two legs, two arms); the message says what."""


@dataclass
class Limb:
    """One side's leg and arm."""

    leg: tuple[str, ...]
    foot: str  # link
    knee: str  # joint
    hip_center: str  # link (retargeting's hip frame)
    arm: tuple[str, ...]
    elbow: str  # joint
    shoulder_center: str  # link (retargeting's shoulder frame)
    wrist: str  # link: child of the arm's last joint
    hand_link: str  # keypoint link at the end of the arm
    palm: str | None  # where the hand's fingers branch off (None: no hand)
    hand: tuple[str, ...]  # the hand's actuated joints
    guesses: dict[str, str] = field(default_factory=dict)  # "elbow" / "knee" -> how it was found


@dataclass
class Body:
    root: str
    pelvis: str
    torso: str
    head_link: str
    waist: tuple[str, ...]
    head: tuple[str, ...]
    sides: dict[str, Limb]
    ungrouped: tuple[str, ...]
    notes: list[str] = field(default_factory=list)
    head_guess: str | None = None
    head_frame: tuple[str, tuple[float, float, float]] | None = None  # a frame to add: (parent link, xyz)


def _movable_below(kin: Kinematics, link: str) -> list[str]:
    """The first movable joints on every downward path from ``link`` (through fixed joints)."""
    out, stack = [], [link]
    while stack:
        here = stack.pop()
        for joint in kin.tree.children(here):
            if kin.tree.movable(joint):
                out.append(joint)
            else:
                stack.append(kin.tree.joint_child[joint])
    return out


def _deepest_common(kin: Kinematics, links: list[str]) -> str:
    paths = [kin.tree.path_links(link) for link in links]
    common = set(paths[0]).intersection(*paths[1:])
    return next(link for link in paths[0] if link in common)


def _movable_path(kin: Kinematics, link: str, stop: str) -> tuple[str, ...]:
    """Movable joints between link ``stop`` and ``link`` below it, top first (empty if not below)."""
    tree = kin.tree
    out = [j for j in tree.ancestors(link) if tree.movable(j) and stop in tree.path_links(tree.joint_parent[j])]
    return tuple(reversed(out))


def _foot(kin: Kinematics, side: float) -> str:
    links = [lk for lk in kin.tree.links if side * kin.frame_pos(lk)[1] > 0.01]
    if not links:
        raise BodyError(f"no link on the robot's {'left' if side > 0 else 'right'} (+y is left)")
    lowest = min(links, key=lambda lk: kin.frame_pos(lk)[2])
    joint = next((j for j in kin.tree.ancestors(lowest) if kin.tree.movable(j)), None)
    if joint is None:
        raise BodyError(f"the lowest link {lowest!r} is not moved by any joint: no leg found")
    below = _movable_below(kin, kin.tree.joint_child[joint])
    while len(below) == 1:  # an ankle's second joint at the same place as its first
        joint = below[0]
        below = _movable_below(kin, kin.tree.joint_child[joint])
    return kin.tree.joint_child[joint]


def _middle_joint(kin: Kinematics, chain: tuple[str, ...], word: str, end: np.ndarray) -> tuple[str, str | None]:
    """The chain's joint named ``word``, else the one farthest from both chain ends (a guess)."""
    named = [j for j in chain if word in j.lower()]
    if len(named) == 1:
        return named[0], None
    start = kin.joint_pos(chain[0])
    inner = chain[1:-1] or chain
    best = max(
        inner, key=lambda j: min(np.linalg.norm(kin.joint_pos(j) - start), np.linalg.norm(kin.joint_pos(j) - end))
    )
    return best, f"no single joint named '{word}': the arm or leg joint farthest from both chain ends"


def _turning_about(kin: Kinematics, joints: tuple[str, ...], axis: int) -> str:
    return max(joints, key=lambda j: abs(kin.joint_axis(j)[axis]))


def _arm(kin: Kinematics, root: str) -> tuple[tuple[str, ...], str | None, tuple[str, ...]]:
    """(arm joints, palm link or None, actuated hand joints) from the arm's first joint."""
    chain = [root]
    link = kin.tree.joint_child[root]
    while True:
        below = _movable_below(kin, link)
        if len(below) == 1:
            chain.append(below[0])
            link = kin.tree.joint_child[below[0]]
            continue
        if not below:
            return tuple(chain), None, ()
        palm = _deepest_common(kin, [kin.tree.joint_parent[j] for j in below])
        hand = [j for j in kin.joints if kin.tree.joint_child[j] in kin.tree.subtree(palm) and j not in kin.mimic]
        return tuple(chain), palm, tuple(hand)


def _hand_link(kin: Kinematics, wrist: str, palm: str | None) -> str:
    """The keypoint at the arm's end: a fixed link named end effector, palm or hand, else the palm."""
    path = (
        kin.tree.path_links(palm)
        if palm
        else sorted(kin.tree.subtree(wrist), key=lambda lk: len(kin.tree.path_links(lk)))
    )
    fixed = [lk for lk in path if wrist in kin.tree.path_links(lk)]
    for word in ("end_effector", "palm", "hand"):
        named = [lk for lk in fixed if word in lk.lower()]
        if named:
            return named[0]
    return palm or fixed[-1]


def _limb(kin: Kinematics, pelvis: str, foot: str, arm_root: str) -> Limb:
    guesses: dict[str, str] = {}
    leg = _movable_path(kin, foot, pelvis)
    knee, why = _middle_joint(kin, leg, "knee", kin.frame_pos(foot))
    if why:
        guesses["knee"] = why
    before_knee = leg[: leg.index(knee)] or leg[:1]
    hip_center = kin.tree.joint_child[_turning_about(kin, before_knee, 1)]
    arm, palm, hand = _arm(kin, arm_root)
    wrist = kin.tree.joint_child[arm[-1]]
    elbow, why = _middle_joint(kin, arm, "elbow", kin.frame_pos(wrist))
    if why:
        guesses["elbow"] = why
    before_elbow = arm[: arm.index(elbow)] or arm[:1]
    shoulder = kin.tree.joint_child[_turning_about(kin, before_elbow, 0)]
    hand_link = _hand_link(kin, wrist, palm)
    return Limb(leg, foot, knee, hip_center, arm, elbow, shoulder, wrist, hand_link, palm, hand, guesses)


def _arm_roots(kin: Kinematics, exclude: set[str]) -> dict[str, str]:
    roots: dict[str, list[str]] = {"left": [], "right": []}
    for joint in kin.joints:
        if joint in exclude or joint in kin.mimic:
            continue
        y, parent_y = kin.joint_pos(joint)[1], kin.frame_pos(kin.tree.joint_parent[joint])[1]
        if abs(y) > SIDE_OFFSET and abs(parent_y) < MIDLINE:
            roots["left" if y > 0 else "right"].append(joint)
    out = {}
    for side, found in roots.items():
        if not found:
            raise BodyError(f"no {side} arm: no joint starts a chain to the robot's {side} from its midline")
        out[side] = max(found, key=lambda j: len(kin.tree.subtree(kin.tree.joint_child[j])))
    return out


def _check_names(body: Body) -> None:
    for side, limb in body.sides.items():
        other = "right" if side == "left" else "left"
        for joint in (*limb.leg, *limb.arm):
            if _SIDE_WORDS[other].search(joint.lower()) and not _SIDE_WORDS[side].search(joint.lower()):
                body.notes.append(f"{joint} is on the robot's {side} (+y is left) but its name says {other}")


def read_body(kin: Kinematics) -> Body:
    """The body structure of the URDF (see the module docstring); BodyError when there is none."""
    feet = {"left": _foot(kin, 1.0), "right": _foot(kin, -1.0)}
    pelvis = _deepest_common(kin, list(feet.values()))
    legs = {j for f in feet.values() for j in _movable_path(kin, f, pelvis)}
    arm_roots = _arm_roots(kin, legs)
    torso = _deepest_common(kin, [kin.tree.joint_parent[j] for j in arm_roots.values()])
    root = kin.tree.root
    waist = tuple(
        j
        for j in kin.joints
        if j not in legs and (j in _movable_path(kin, torso, root) or j in _movable_path(kin, pelvis, root))
    )
    sides = {side: _limb(kin, pelvis, feet[side], arm_roots[side]) for side in ("left", "right")}
    used = set(legs) | set(waist) | {j for limb in sides.values() for j in (*limb.arm, *limb.hand)}
    below_torso = kin.tree.subtree(torso)
    head = tuple(
        j for j in kin.joints if j not in used and j not in kin.mimic and kin.tree.joint_child[j] in below_torso
    )
    ungrouped = tuple(j for j in kin.joints if j not in used and j not in head and j not in kin.mimic)
    body = Body(root, pelvis, torso, "", waist, head, sides, ungrouped)
    if head:
        body.head_link = max((kin.tree.joint_child[j] for j in head), key=lambda lk: len(kin.tree.path_links(lk)))
    else:
        _headless(kin, body, [kin.joint_pos(j)[2] for j in arm_roots.values()])
    _check_names(body)
    return body


HEAD_FRAME = "head_center"  # the frame added for a head fixed to the torso whose link origin is low


def _inertial_origin(kin: Kinematics, link: str) -> np.ndarray | None:
    import xml.etree.ElementTree as ET

    for node in ET.fromstring(kin.text).findall("link"):
        origin = node.find("inertial/origin") if node.attrib.get("name") == link else None
        if origin is not None:
            return np.array([float(v) for v in origin.attrib.get("xyz", "0 0 0").split()])
    return None


def _headless(kin: Kinematics, body: Body, shoulders: list[float]) -> None:
    """Head keypoint of a robot without head joints: a link named head fixed to the torso (its mass
    centre when the link's origin lies below the shoulders), else the highest link fixed to it."""
    fixed = sorted(kin.tree.rigid_links(body.torso))
    named = [lk for lk in fixed if "head" in lk.lower()]
    top = min(shoulders)
    if named:
        link = named[0]
        body.head_link, body.head_guess = link, "no head joints: the link named head, fixed to the torso"
        centre = _inertial_origin(kin, link)
        if kin.frame_pos(link)[2] < top and centre is not None:
            world = kin.frame_pos(link) + kin.frame_rot(link) @ centre
            if world[2] > top:
                body.head_link = HEAD_FRAME
                body.head_frame = (link, tuple(round(float(v), 4) for v in centre))  # type: ignore[assignment]
                body.head_guess = f"no head joints: the mass centre of {link} (its origin lies below the shoulders)"
        return
    body.head_link = max(fixed, key=lambda lk: kin.frame_pos(lk)[2])
    body.head_guess = "no head joints: the highest link fixed to the torso"
