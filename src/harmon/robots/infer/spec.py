"""``harmon robot init``'s reading of a URDF: a complete spec draft, every guess marked.

The parts come from ``body.py`` (groups, sides, keypoint links), ``hands.py`` (fingers),
``soles.py`` (the sole), ``tpose.py`` (the T pose and arm reach), ``standing.py`` (the standing
pose), ``contacts.py`` (pairs to ignore), ``execution.py`` (accelerations) and
``fit_residual.py`` (how well a human fits); this module puts them into the spec's fields.

The chest frame (``retarget.frames.spine3``) is where the shoulders hang from: the torso link when
its origin lies near the shoulders' height, else a frame fixed to it between the shoulder centres
(the G1's torso link has its origin at the waist joint, 25 cm below the shoulders: the shape fit
would otherwise put a human's shoulders that far off).
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np

from harmon.robots.infer.body import Body, BodyError, read_body
from harmon.robots.infer.contacts import structural, touching_pairs
from harmon.robots.infer.draft import Draft
from harmon.robots.infer.execution import accelerations, group_settings
from harmon.robots.infer.hands import read_hand
from harmon.robots.infer.kinematics import Kinematics
from harmon.robots.infer.soles import read_sole
from harmon.robots.infer.standing import CLEARANCE, StandingPose, propose_standing
from harmon.robots.infer.tpose import arm_reach, solve_arm
from harmon.robots.spec import SPEC_VERSION, SpecError

SIDES = {"left": 1.0, "right": -1.0}
TPOSE_TOLERANCE = 0.03  # [m] a T pose further than this from straight-out arms is reported
REACH_SHARE = 0.97  # the judge's reach: a little short of the straight arm
DEFAULT_ACCELERATION = 60.0  # [rad/s^2] for joints without a URDF effort
FINGER_VELOCITY = 6.0  # [rad/s] for joints without a URDF velocity limit
CHEST = "chest_center"  # the frame added when the torso link's origin lies far below the shoulders
CHEST_DROP = 0.1  # [m] ... more than this below the shoulder centres


def robot_name(urdf: Path) -> str:
    """A registry-style name from the URDF's ``<robot name>`` (or file name): lower case, ``_``."""
    import xml.etree.ElementTree as ET

    raw = ET.parse(urdf).getroot().attrib.get("name") or urdf.stem
    name = re.sub(r"[^a-z0-9_.-]+", "_", raw.lower()).strip("_.-")
    return name or "robot"


def _abduction(kin: Kinematics, joint: str, elbow_link: str, side: float) -> int:
    """+1 if turning ``joint`` positively swings the elbow away from the body at the zero pose: out
    to the side for an arm hanging down, up for one already held out (both count)."""
    moved = kin.placements(kin.configuration({joint: 0.1}))
    step = kin.frame_pos(elbow_link, moved) - kin.frame_pos(elbow_link)
    return 1 if side * step[1] + step[2] > 0 else -1


def _groups(body: Body) -> dict[str, tuple[str, ...]]:
    left, right = body.sides["left"], body.sides["right"]
    return {
        "legs": (*left.leg, *right.leg),
        "waist": body.waist,
        "head": body.head,
        "left_arm": left.arm,
        "right_arm": right.arm,
        "left_hand": left.hand,
        "right_hand": right.hand,
    }


def _frames(draft: Draft, kin: Kinematics, body: Body) -> None:
    child = kin.tree.joint_child
    if body.head_frame is not None:
        parent, xyz = body.head_frame
        draft.set(f"frames.{body.head_link}", {"parent": parent, "xyz": list(xyz)}, guess=body.head_guess)
    draft.set("keypoints.pelvis", body.pelvis)
    draft.set("keypoints.torso", body.torso)
    draft.set("keypoints.head", body.head_link, guess=body.head_guess)
    draft.set("retarget.frames.pelvis", body.pelvis)
    for side, short in (("left", "l"), ("right", "r")):
        limb = body.sides[side]
        draft.set(f"keypoints.{side}_hand", limb.hand_link)
        draft.set(f"keypoints.{side}_shoulder", child[limb.arm[0]])
        draft.set(f"keypoints.{side}_elbow", child[limb.elbow], guess=limb.guesses.get("elbow"))
        draft.set(f"keypoints.{side}_foot", limb.foot)
        draft.set(f"retarget.frames.{short}_hip", limb.hip_center, guess="the hip joint turning about the lateral axis")
        draft.set(f"retarget.frames.{short}_knee", child[limb.knee], guess=limb.guesses.get("knee"))
        draft.set(f"retarget.frames.{short}_ankle", limb.foot)
        draft.set(
            f"retarget.frames.{short}_shoulder",
            limb.shoulder_center,
            guess="the shoulder joint turning about the forward axis",
        )
        draft.set(f"retarget.frames.{short}_elbow", child[limb.elbow], guess=limb.guesses.get("elbow"))
        draft.set(f"retarget.frames.{short}_wrist", limb.wrist)
    draft.set("retarget.frames.spine3", _chest(draft, kin, body))
    draft.set("retarget.frames.head", body.head_link, guess=body.head_guess)


def _chest(draft: Draft, kin: Kinematics, body: Body) -> str:
    """The chest frame (see the module docstring), added to ``draft`` when it is not the torso link."""
    shoulders = np.mean([kin.frame_pos(limb.shoulder_center) for limb in body.sides.values()], axis=0)
    torso = kin.frame_pos(body.torso)
    if shoulders[2] - torso[2] <= CHEST_DROP:
        return body.torso
    offset = kin.frame_rot(body.torso).T @ (shoulders - torso)  # in the torso link's frame
    drop = 100 * (shoulders[2] - torso[2])
    why = f"between the shoulder centres: the origin of {body.torso}, which they hang from, lies {drop:.0f} cm lower"
    draft.set(f"frames.{CHEST}", {"parent": body.torso, "xyz": [round(float(v), 4) for v in offset]}, guess=why)
    return CHEST


def _sole(draft: Draft, kin: Kinematics, body: Body) -> None:
    soles = {side: read_sole(kin, body.sides[side].foot) for side in SIDES}
    left, right = soles["left"], soles["right"]
    if left is None or right is None:
        draft.undecided["sole"] = (
            "the foot links have neither collision nor visual shapes: measure the sole and fill [sole] in"
        )
        return
    guess = None if left.source == "collision" else "from the foot's visual shapes (it has no collision shapes)"
    draft.set("sole.offset", left.offset, guess=guess)
    draft.set("sole.half_length", round(0.5 * (left.half_length + right.half_length), 4))
    draft.set("sole.half_width", round(0.5 * (left.half_width + right.half_width), 4))
    draft.set("sole.center_x", round(0.5 * (left.center_x + right.center_x), 4))
    draft.set("sole.center_y", round(0.5 * (left.center_y - right.center_y), 4))


def _hands(draft: Draft, kin: Kinematics, body: Body) -> None:
    for side in SIDES:
        limb = body.sides[side]
        if limb.palm is None:
            draft.notes.append(f"the {side} arm ends without finger joints: no {side} hand")
            continue
        hand = read_hand(kin, limb.palm, limb.hand)
        if not hand.fingers:
            draft.notes.append(f"no finger of the {side} hand curls: no {side} hand")
            continue
        draft.set(f"hands.{side}.title", "")
        if hand.thumb_rotation is not None:
            draft.set(f"hands.{side}.thumb_rotation", hand.thumb_rotation, guess=hand.guesses.get("thumb_rotation"))
        for role, finger in hand.fingers.items():
            draft.set(
                f"hands.{side}.fingers.{role}",
                finger.joints,
                guess=hand.guesses.get(f"fingers.{role}") or hand.guesses.get("fingers"),
            )
        draft.notes += [f"{side} hand: {n}" for n in hand.notes]


def infer_spec(urdf: Path, spec_file: Path, name: str | None = None) -> Draft:
    """The spec draft for ``urdf``, its path written relative to ``spec_file``'s folder."""
    urdf = Path(urdf).resolve()
    kin = Kinematics.load(urdf)
    try:
        body = read_body(kin)
    except BodyError as exc:
        raise SpecError(str(urdf), "", f"cannot read a humanoid from this URDF: {exc}") from None
    draft = Draft(notes=list(body.notes))
    draft.set("version", SPEC_VERSION)
    draft.set("name", name or robot_name(urdf))
    draft.set("title", "")
    relative = os.path.relpath(urdf, Path(spec_file).resolve().parent)
    draft.set("urdf", relative if not relative.startswith(os.path.join("..", "..", "..")) else str(urdf))
    draft.set("root_frame", kin.tree.root)
    _sole(draft, kin, body)
    groups = _groups(body)
    for group, joints in groups.items():
        draft.set(f"groups.{group}", list(joints))
    if body.ungrouped:
        draft.notes.append(f"in no group (the IK keeps them at zero): {', '.join(body.ungrouped)}")
    t_pose: dict[str, float] = {}
    reach = []
    for side, sign in SIDES.items():
        limb = body.sides[side]
        angles, error = solve_arm(kin, limb, sign)
        t_pose |= angles
        if error > TPOSE_TOLERANCE:
            draft.notes.append(f"the {side} arm reaches its T pose only within {100 * error:.1f} cm")
        roll = kin.tree.parent_joint[limb.shoulder_center]
        elbow_link = kin.tree.joint_child[limb.elbow]
        wrist = list(limb.arm[limb.arm.index(limb.elbow) + 1 :])
        draft.set(
            f"arms.{side}",
            {"shoulder_roll": roll, "abduction": _abduction(kin, roll, elbow_link, sign), "wrist": wrist},
        )
        reach.append(arm_reach(kin, limb, kin.tree.joint_child[limb.arm[0]], angles))
    draft.set("arms.reach", round(REACH_SHARE * float(np.mean(reach)), 3))
    hands = {lk for limb in body.sides.values() if limb.palm for lk in kin.tree.subtree(limb.palm)}
    _hands(draft, kin, body)
    _frames(draft, kin, body)
    draft.set("retarget.t_pose", t_pose)
    _standing(draft, propose_standing(kin, body, {s: draft.get(f"arms.{s}.abduction") for s in SIDES}, hands))
    body_joints = tuple(j for g, js in groups.items() for j in js)
    acc = accelerations(kin, body_joints, [{}, t_pose])
    by_group, by_joint = group_settings(groups, acc)
    draft.set("execution.acceleration", DEFAULT_ACCELERATION, guess="for joints without a URDF effort")
    draft.set("execution.finger_velocity", FINGER_VELOCITY, guess="only where the URDF gives no velocity limit")
    draft.set("execution.groups", by_group, guess="kp and armature are generic values; accelerations from efforts")
    draft.set("execution.joints", by_joint)
    draft.set("editing.head_cues", "head" if body.head else "none")
    _contacts(draft, kin, hands)
    movable = len(kin.joints)
    draft.set("expect.movable_joints", movable)
    draft.set("expect.mimic_joints", len(kin.mimic))
    draft.set("expect.groups", {g: len(js) for g, js in groups.items() if js})
    _fit_warnings(draft, Path(spec_file).resolve())
    return draft


def _contacts(draft: Draft, kin: Kinematics, hands: set[str]) -> None:
    """Structural neighbours touching at the zero pose are ignored; other touching pairs are warned of."""
    touching = touching_pairs(kin, hands)
    ignored = [pair for pair in touching if structural(kin, *pair)]
    why = "structural neighbours whose collision shapes touch at the zero pose"
    draft.set("collisions.ignore", ignored, guess=why if ignored else None)
    for a, b in touching:
        if [a, b] not in ignored:
            draft.warnings.append(
                f"{a} and {b} collide at the zero pose (not ignored: a motion that keeps them so fails)"
            )


def _standing(draft: Draft, pose: StandingPose) -> None:
    """``retarget.stand_pose`` and a warning line per link pair the arms hanging down meet."""
    for gap in pose.colliding:
        a, b = gap.links
        draft.warnings.append(
            f"{a} and {b} collide in the standing pose with the arms hanging down ({-100 * gap.distance:.1f} cm deep)"
        )
    for side, gap in pose.clearance.items():
        if gap.distance < CLEARANCE and (pose.abduction[side] > 0 or gap.distance <= 0):
            a, b = gap.links
            draft.warnings.append(f"{a} and {b} stay {100 * gap.distance:.1f} cm apart in the proposed standing pose")
    if not pose.angles:
        return
    turned = ", ".join(f"{side} {pose.abduction[side]:.2f} rad" for side in pose.clearance)
    closest = min(gap.distance for gap in pose.clearance.values())
    why = f"the arms hanging down, elbows a little bent, turned away from the body ({turned}): {100 * closest:.1f} cm clear of it"
    draft.set("retarget.stand_pose", pose.angles, guess=why)


def _fit_warnings(draft: Draft, spec_file: Path) -> None:
    """A warning line per joint pair whose T-pose fit residual on a reference body exceeds the limit."""
    from harmon.errors import HarmonError
    from harmon.robots.infer.fit_residual import RESIDUAL_LIMIT, large_residuals
    from harmon.robots.model import RobotModel
    from harmon.robots.spec import validate_spec

    try:
        robot = RobotModel(validate_spec(draft.values, spec_file))
    except HarmonError:  # an undecided field: `harmon robot check` names it
        return
    for pair in large_residuals(robot):
        draft.warnings.append(
            f"the T-pose fit misses {pair.frame} (SMPL {pair.joint}) by {100 * pair.residual:.1f} cm, "
            f"over {100 * RESIDUAL_LIMIT:.0f} cm: check retarget.frames.{pair.joint}"
        )
