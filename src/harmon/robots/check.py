"""What a loaded robot can do, and whether its spec agrees with its URDF (``harmon robot check``).

Loading already proves that every name in the spec exists. On top of that the check measures,
by forward kinematics: the T pose (elbows and wrists level with the shoulder and out to the side),
the sides (the left hand and foot at +y), the sole (its corners below the foot frames and the
pelvis above them), and the ``[expect]`` counts; it lists the groups with their degrees of freedom,
the hands' fingers, which head angles the editing stage can make, and the execution backends.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from harmon.robots.model import RobotModel
from harmon.robots.spec import FINGER_ROLES, GROUPS

TPOSE_TOLERANCE = 0.05  # [m] elbows and wrists this close to level at the T pose


@dataclass
class RobotReport:
    robot: RobotModel
    facts: list[tuple[str, str]] = field(default_factory=list)  # (what, description)
    problems: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.problems


def _head(robot: RobotModel) -> str:
    from harmon.edit.head import head_mapping

    mapping = head_mapping(robot)
    if not mapping.joints:
        return "none: head cues are reported as not possible on this robot"
    made = ", ".join(f"{a} ({mapping.joints[a]})" for a in ("yaw", "pitch", "roll") if a in mapping.joints)
    missing = f"; not possible: {', '.join(mapping.missing)}" if mapping.missing else ""
    return f"carried by the {mapping.carrier}: {made}{missing}"


def _hands(robot: RobotModel) -> str:
    parts = []
    for side in ("left", "right"):
        hand = robot.spec.hands.get(side)
        if hand is None:
            parts.append(f"{side}: none")
            continue
        roles = robot.spec.finger_roles(side)
        turn = " + thumb rotation" if hand.thumb_rotation else ""
        missing = [r for r in FINGER_ROLES if r not in roles]
        lacks = f" (no {', '.join(missing)})" if missing else ""
        parts.append(f"{side}: {len(hand.joints())} joints, {', '.join(roles)}{turn}{lacks}")
    return "; ".join(parts)


def hands_summary(robot: RobotModel) -> str:
    """One line for listings: the hands' title, actuated joints and fingers."""
    hands = robot.spec.hands
    if not hands:
        return "none"
    side = "left" if "left" in hands else "right"
    title = hands[side].title or "hand"
    count = f"{len(hands)} x {title}" if len(hands) > 1 else title
    return f"{count} ({len(robot.spec.groups[f'{side}_hand'])} DoF, {len(robot.spec.finger_roles(side))} fingers)"


def _measure(robot: RobotModel, report: RobotReport) -> None:
    spec = robot.spec
    keys = spec.keypoints
    frames = [keys[k] for k in ("left_hand", "right_hand", "left_foot", "right_foot", "pelvis", "head")]
    frames += [
        spec.retarget_frames[k] for k in ("l_shoulder", "l_elbow", "l_wrist", "r_shoulder", "r_elbow", "r_wrist")
    ]
    q = robot.to_q(np.zeros(3), np.array([1.0, 0, 0, 0]), robot.t_pose_joint_pos())
    pos, rot = robot.frame_placements(q, frames)
    p = pos[0]
    if not (p[0, 1] > 0 > p[1, 1] and p[2, 1] > 0 > p[3, 1]):
        report.problems.append("the left hand and foot are not at +y (the robot's left) and the right ones at -y")
    for side, (sh, el, wr) in (("left", (6, 7, 8)), ("right", (9, 10, 11))):
        level = max(abs(p[el, 2] - p[sh, 2]), abs(p[wr, 2] - p[sh, 2]))
        out = (1 if side == "left" else -1) * (p[wr, 1] - p[sh, 1])
        if level > TPOSE_TOLERANCE or out < 0.1:
            report.problems.append(
                f"retarget.t_pose: the {side} arm is not straight out to the side "
                f"(wrist {100 * (p[wr, 2] - p[sh, 2]):+.0f} cm above the shoulder, {100 * out:.0f} cm out)"
            )
    sole = spec.sole.corners()
    corners = [p[k] + sole @ rot[0, k].T for k in (2, 3)]
    lowest = min(float(c[:, 2].min()) for c in corners)
    if not p[4, 2] > lowest + 0.3:
        report.problems.append("sole: the soles are not well below the pelvis (check sole.offset)")
    height = p[5, 2] - lowest
    report.facts.append(("size", f"head keypoint {100 * height:.0f} cm above the soles at the zero pose"))


def check_robot(robot: RobotModel) -> RobotReport:
    """The capability report of ``robot`` with any problem found."""
    spec = robot.spec
    report = RobotReport(robot)
    report.facts.append(("urdf", str(robot.urdf_path)))
    report.facts.append(("joints", f"{len(robot.joint_names)} movable ({len(robot.mimic)} mimic)"))
    sizes = ", ".join(f"{g} {len(spec.groups[g])}" for g in GROUPS if spec.groups[g])
    report.facts.append(("groups (DoF)", sizes))
    report.facts.append(("hands", _hands(robot)))
    report.facts.append(("head cues", _head(robot)))
    report.facts.append(("arm reach", f"{100 * spec.arms.reach:.0f} cm"))
    backends = "dry-run" + (", grx (Fourier GRx)" if spec.adapters.grx is not None else "")
    report.facts.append(("execute", f"locomotion + upper body; backends {backends}"))
    _measure(robot, report)
    expect = spec.expect
    if expect.movable_joints is not None and expect.movable_joints != len(robot.joint_names):
        report.problems.append(f"expect.movable_joints: {expect.movable_joints}, the URDF has {len(robot.joint_names)}")
    if expect.mimic_joints is not None and expect.mimic_joints != len(robot.mimic):
        report.problems.append(f"expect.mimic_joints: {expect.mimic_joints}, the URDF has {len(robot.mimic)}")
    for group, size in expect.groups.items():
        if len(spec.groups[group]) != size:
            report.problems.append(f"expect.groups.{group}: {size}, the spec lists {len(spec.groups[group])}")
    ungrouped = [n for n in robot.actuated_names if spec.group_of(n) is None]
    if ungrouped:
        report.facts.append(("in no group", ", ".join(ungrouped)))
    return report
