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
(gear ratio 1), as MuJoCo gets it as joint armature, so both count the same inertia.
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

from harmon.execute.physics.legs import Leg, legs_of
from harmon.execute.physics.support import FootSupport, foot_support
from harmon.robots.model import RobotModel

log = logging.getLogger(__name__)

HAND_GROUPS = ("left_hand", "right_hand")
FOOT_FRAMES = {"left": "left_foot", "right": "right_foot"}  # names placo's humanoid tools require
SOLE_FRAMES = {"left": "left_sole", "right": "right_sole"}
TRUNK_FRAME = "trunk"
GENERIC_ARMATURE = 0.01  # [kg m^2] for a joint the spec gives none


@dataclass(frozen=True)
class ControlModel:
    placo: Any  # placo.HumanoidRobot
    joints: tuple[str, ...]  # controlled joints, in placo's order (q[7:], qd[6:])
    efforts: np.ndarray  # (A,) [N m] URDF effort limits of ``joints``
    legs: tuple[Leg, Leg]
    supports: dict[str, FootSupport]  # side -> support of that foot
    mass: float  # [kg]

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
    efforts = np.array([wrapper.model.effortLimit[wrapper.get_joint_v_offset(j)] for j in joints])
    log.debug("control model: %d joints, %.1f kg", len(joints), mass)
    return ControlModel(wrapper, joints, efforts, legs, supports, mass)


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
