"""The robot as the whole-body controller and the walking pattern generator see it (placo).

Built from the same prepared URDF as every other stage, changed in a copy:

- the hand joints (and any mimic joint) become fixed: the fingers are light and run on their own
  position servos in MuJoCo; their mass stays, lumped into the palm;
- visual and collision elements are dropped (the controller needs none; loading takes 0.04 s
  instead of 5 s);
- frames are added for placo's humanoid tools: ``left_foot`` / ``right_foot`` on each sole at the
  centre of the region where the walking pattern generator keeps the ZMP, ``left_sole`` /
  ``right_sole`` at the centre of the controller's contact rectangle, and ``trunk`` on the root
  link. A URDF link already bearing one of those names is renamed in the copy.

The rotor armature of the spec's ``[execution]`` settings is given to placo as rotor inertia
(gear ratio 1), as MuJoCo gets it as joint armature, so both count the same inertia. Its joint
speed limits are ``VELOCITY_SHARE`` of the URDF's.
"""

from __future__ import annotations

import logging
import os
import tempfile
import xml.etree.ElementTree as ET
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from harmon.execute.physics.legs import Leg, joint_axis, legs_of
from harmon.execute.physics.support import FootSupport, foot_support
from harmon.robots.model import RobotModel
from harmon.robots.spec_parts import Walking

log = logging.getLogger(__name__)

HAND_GROUPS = ("left_hand", "right_hand")
FOOT_FRAMES = {"left": "left_foot", "right": "right_foot"}  # names placo's humanoid tools require
SOLE_FRAMES = {"left": "left_sole", "right": "right_sole"}
TRUNK_FRAME = "trunk"
GENERIC_ARMATURE = 0.01  # [kg m^2] for a joint the spec gives none
VELOCITY_SHARE = 0.95  # [-] of the URDF velocity limits the controller asks for (MuJoCo's step may
# carry a joint a little past what the QP asked: the simulated motion stays inside the limits)
TOP_KNEE = 0.25  # [rad] knees never straighter than this under a centre-of-mass reference (no singular legs)


@dataclass(frozen=True)
class ControlModel:
    placo: Any  # placo.HumanoidRobot
    joints: tuple[str, ...]  # controlled joints, in placo's order (q[7:], qd[6:])
    efforts: np.ndarray  # (A,) [N m] URDF effort limits of ``joints``
    legs: tuple[Leg, Leg]
    supports: dict[str, FootSupport]  # side -> support of that foot
    mass: float  # [kg]
    leg_length: float  # [m] hip roll joint to sole, standing straight
    walking: Walking  # the spec's walking limits, unset lengths filled for ``leg_length``
    walk_height: float  # [m] centre of mass above the soles with the knees at ``walking.knee_bend``
    walk_posture: dict[str, float]  # leg joint -> [rad] the legs of ``walk_height``
    top_height: float  # [m] highest centre of mass the controller asks for: knees bent TOP_KNEE
    stance_width: float  # [m] between the feet's ZMP-region centres, every joint at zero

    def sole_in_foot(self, side: str) -> np.ndarray:
        """(4, 4) the sole frame (contact centre) in the foot frame (ZMP region centre)."""
        support = self.supports[side]
        out = np.eye(4)
        out[:2, 3] = support.contact.center - support.zmp.center
        return out


def fixed_joints(robot: RobotModel) -> set[str]:
    """Movable URDF joints the controller holds fixed: the hands' and every mimic joint."""
    hands = {j for g in HAND_GROUPS for j in robot.spec.groups[g]}
    return hands | set(robot.mimic_joints)


def build_control_model(robot: RobotModel) -> ControlModel:
    """placo model of ``robot`` (see the module docstring); refuses a robot without 6-joint legs."""
    import placo

    legs = legs_of(robot)
    mass = float(sum(inertia.mass for inertia in robot.model.inertias))
    margin = robot.spec.execution.whole_body.support_margin
    supports = {leg.side: foot_support(robot, leg, margin, mass) for leg in legs}
    text = _control_urdf(robot, fixed_joints(robot), supports)
    with _quiet_stderr(), tempfile.TemporaryDirectory() as folder:
        wrapper = placo.HumanoidRobot(folder, placo.Flags.ignore_collisions, text)
    joints = tuple(wrapper.joint_names())
    offsets = [wrapper.get_joint_offset(j) for j in joints]
    if offsets != list(range(7, 7 + len(joints))):
        raise RuntimeError(f"unexpected placo joint layout {offsets[:5]} ...")
    for joint in joints:
        wrapper.set_rotor_inertia(joint, _armature(robot, joint))
        wrapper.set_gear_ratio(joint, 1.0)
        limit = float(wrapper.model.velocityLimit[wrapper.get_joint_v_offset(joint)])
        wrapper.set_velocity_limit(joint, VELOCITY_SHARE * limit)
    efforts = np.array([wrapper.model.effortLimit[wrapper.get_joint_v_offset(j)] for j in joints])
    length = leg_length(robot, legs[0], supports[legs[0].side])
    log.debug("control model: %d joints, %.1f kg, legs %.2f m", len(joints), mass, length)
    walking = robot.spec.execution.walking.for_leg(length)
    height = bent_com_height(robot, legs, supports, walking.knee_bend)
    posture = bent_legs(robot, legs, walking.knee_bend)
    top = bent_com_height(robot, legs, supports, TOP_KNEE)
    width = stance_width(robot, legs, supports)
    return ControlModel(wrapper, joints, efforts, legs, supports, mass, length, walking, height, posture, top, width)


def stance_width(robot: RobotModel, legs: tuple[Leg, Leg], supports: dict[str, FootSupport]) -> float:
    """[m] lateral distance of the two feet's ZMP-region centres with every joint at zero."""
    model, data = robot.model, robot.data
    pin.forwardKinematics(model, data, pin.neutral(model))
    pin.updateFramePlacements(model, data)
    y = [data.oMf[robot.frame_id(leg.foot)].act(np.array([*supports[leg.side].zmp.center, 0.0]))[1] for leg in legs]
    return float(abs(y[0] - y[1]))


def bent_legs(robot: RobotModel, legs: tuple[Leg, Leg], knee: float) -> dict[str, float]:
    """Leg joint -> [rad]: each leg's pitch joints at -knee/2, knee, -knee/2 (hip, knee, ankle: its
    three pitch joints in order, the knee bending the way its range allows), the others at zero."""
    out = {j: 0.0 for leg in legs for j in leg.joints}
    for leg in legs:
        pitch = [j for j in leg.joints if _pitches(robot, j)][:3]
        if len(pitch) == 3:
            i = robot.index(pitch[1])
            sign = 1.0 if robot.upper[i] >= -robot.lower[i] else -1.0
            out.update(zip(pitch, (-0.5 * sign * knee, sign * knee, -0.5 * sign * knee), strict=True))
    return out


def bent_com_height(robot: RobotModel, legs: tuple[Leg, Leg], supports: dict[str, FootSupport], knee: float) -> float:
    """[m] centre of mass above the lower sole with the legs :func:`bent_legs`, the rest at zero."""
    model, data = robot.model, robot.data
    q = pin.neutral(model)
    for joint, value in bent_legs(robot, legs, knee).items():
        q[model.joints[model.getJointId(joint)].idx_q] = value
    com = pin.centerOfMass(model, data, q)
    pin.updateFramePlacements(model, data)
    soles = [data.oMf[robot.frame_id(leg.foot)].act(np.array([0.0, 0.0, supports[leg.side].sole_z]))[2] for leg in legs]
    return float(com[2] - min(soles))


def _pitches(robot: RobotModel, joint: str) -> bool:
    """Whether ``joint`` turns about the robot's lateral (y) axis at the neutral pose."""
    model, data = robot.model, robot.data
    pin.forwardKinematics(model, data, pin.neutral(model))
    jid = model.getJointId(joint)
    axis = data.oMi[jid].rotation @ joint_axis(model, jid)
    return abs(axis[1]) > 0.9


def leg_length(robot: RobotModel, leg: Leg, support: FootSupport) -> float:
    """[m] height of the leg's first joint above its sole, every joint at zero."""
    model, data = robot.model, robot.data
    pin.forwardKinematics(model, data, pin.neutral(model))
    pin.updateFramePlacements(model, data)
    hip = data.oMi[model.getJointId(leg.joints[0])].translation
    foot = data.oMf[robot.frame_id(leg.foot)]
    sole = foot.act(np.array([0.0, 0.0, support.sole_z]))
    return float(hip[2] - sole[2])


def _armature(robot: RobotModel, joint: str) -> float:
    group = robot.spec.group_of(joint)
    value = robot.spec.execution.setting(joint, group, "armature")
    return GENERIC_ARMATURE if value is None else value


def _control_urdf(robot: RobotModel, fixed: set[str], supports: dict[str, FootSupport]) -> str:
    root = ET.fromstring(robot.urdf_text)
    for element in root.findall("mujoco"):
        root.remove(element)
    for link in root.iter("link"):
        for tag in ("visual", "collision"):
            for element in link.findall(tag):
                link.remove(element)
    for joint in root.iter("joint"):
        if joint.attrib.get("name") in fixed:
            joint.attrib["type"] = "fixed"
            for tag in ("mimic", "limit", "axis", "dynamics", "safety_controller"):
                for element in joint.findall(tag):
                    joint.remove(element)
    renamed: dict[str, str] = {}
    for name in (*FOOT_FRAMES.values(), *SOLE_FRAMES.values(), TRUNK_FRAME):
        renamed.update(_rename_link(root, name))
    for side, support in supports.items():
        zmp, contact = support.zmp.center, support.contact.center
        parent = renamed.get(support.link, support.link)
        _add_frame(root, FOOT_FRAMES[side], parent, (zmp[0], zmp[1], support.sole_z))
        _add_frame(root, SOLE_FRAMES[side], parent, (contact[0], contact[1], support.sole_z))
    _add_frame(root, TRUNK_FRAME, renamed.get(robot.spec.root_frame, robot.spec.root_frame), (0.0, 0.0, 0.0))
    return ET.tostring(root, encoding="unicode")


def _rename_link(root: ET.Element, name: str) -> dict[str, str]:
    """Give a URDF link called ``name`` another name (its joints follow), freeing ``name``."""
    if not any(link.attrib.get("name") == name for link in root.iter("link")):
        return {}
    new = f"{name}_urdf"
    for link in root.iter("link"):
        if link.attrib.get("name") == name:
            link.attrib["name"] = new
    for joint in root.iter("joint"):
        for tag in ("parent", "child"):
            element = joint.find(tag)
            if element is not None and element.attrib.get("link") == name:
                element.attrib["link"] = new
    return {name: new}


def _add_frame(root: ET.Element, name: str, parent: str, xyz: tuple[float, float, float]) -> None:
    ET.SubElement(root, "link", name=name)
    joint = ET.SubElement(root, "joint", name=f"{name}_frame", type="fixed")
    ET.SubElement(joint, "parent", link=parent)
    ET.SubElement(joint, "child", link=name)
    ET.SubElement(joint, "origin", xyz=" ".join(f"{v:.6f}" for v in xyz), rpy="0 0 0")


@contextmanager
def _quiet_stderr():
    """Silence what placo's C++ constructor prints on stderr (frame names of its own robots)."""
    try:
        saved = os.dup(2)
    except OSError:  # pragma: no cover - no stderr to silence
        yield
        return
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
            yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)
