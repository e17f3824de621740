"""Body parts of a robot's links, from its kinematic tree and the spec's joint groups.

Every URDF link belongs to one coarse part: ``left_hand`` / ``right_hand`` (the palm, where the
hand's finger joints branch off, and everything beyond it), ``left_arm`` / ``right_arm``,
``head``, ``left_leg`` / ``right_leg``, ``torso`` and ``pelvis``. A link takes the group of the
nearest movable joint above it; links under the waist joints are the ``pelvis`` when the feet hang
from them (a robot whose URDF root is its chest) and the ``torso`` otherwise; the root link is the
other of the two. Self-collision reports, arm avoidance and the simulation's hand exclusions read
these parts instead of link-name prefixes.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cached_property

from harmon.robots.spec import ARM_GROUPS, HAND_GROUPS, RobotSpec

ARM_AND_HEAD_GROUPS: tuple[str, ...] = (*ARM_GROUPS, "head", *HAND_GROUPS)  # part = group


@dataclass(frozen=True)
class KinematicTree:
    """Links and joints of a URDF: each link's parent joint, each joint's parent link and type."""

    parent_joint: dict[str, str]  # child link -> joint
    joint_parent: dict[str, str]  # joint -> parent link
    joint_child: dict[str, str]  # joint -> child link
    joint_type: dict[str, str]  # joint -> URDF type
    links: tuple[str, ...]

    @classmethod
    def of(cls, urdf_text: str) -> KinematicTree:
        root = ET.fromstring(urdf_text)
        parent_joint, joint_parent, joint_child, joint_type = {}, {}, {}, {}
        for joint in root.findall("joint"):
            name = joint.attrib["name"]
            parent, child = joint.find("parent"), joint.find("child")
            if parent is None or child is None:
                continue
            joint_parent[name], joint_child[name] = parent.attrib["link"], child.attrib["link"]
            joint_type[name] = joint.attrib.get("type", "fixed")
            parent_joint[child.attrib["link"]] = name
        links = tuple(link.attrib["name"] for link in root.findall("link"))
        return cls(parent_joint, joint_parent, joint_child, joint_type, links)

    @cached_property
    def root(self) -> str:
        return next(link for link in self.links if link not in self.parent_joint)

    def ancestors(self, link: str) -> list[str]:
        """Joints from ``link`` up to the root, nearest first."""
        out = []
        while link in self.parent_joint:
            joint = self.parent_joint[link]
            out.append(joint)
            link = self.joint_parent[joint]
        return out

    def path_links(self, link: str) -> list[str]:
        """Links from ``link`` up to the root, ``link`` first."""
        return [link, *(self.joint_parent[j] for j in self.ancestors(link))]

    def movable(self, joint: str) -> bool:
        return self.joint_type.get(joint, "fixed") not in ("fixed", "floating")

    def children(self, link: str) -> list[str]:
        """Joints whose parent is ``link``."""
        return [j for j, p in self.joint_parent.items() if p == link]

    def subtree(self, link: str) -> set[str]:
        """``link`` and every link below it."""
        out, stack = set(), [link]
        while stack:
            here = stack.pop()
            out.add(here)
            stack.extend(self.joint_child[j] for j in self.children(here))
        return out

    def rigid_links(self, link: str) -> set[str]:
        """``link`` and the links fixed to it (below it through fixed joints only)."""
        out, stack = set(), [link]
        while stack:
            here = stack.pop()
            out.add(here)
            stack.extend(self.joint_child[j] for j in self.children(here) if not self.movable(j))
        return out


def palm_link(tree: KinematicTree, hand_joints: tuple[str, ...]) -> str | None:
    """The deepest link above every joint of a hand (where its fingers branch off)."""
    if not hand_joints:
        return None
    paths = [tree.path_links(tree.joint_parent[j]) for j in hand_joints if j in tree.joint_parent]
    if not paths:
        return None
    common = set(paths[0]).intersection(*paths[1:])
    return next(link for link in paths[0] if link in common)


def link_parts(tree: KinematicTree, spec: RobotSpec) -> dict[str, str]:
    """Link name -> body part (see the module docstring)."""
    group_of = {j: g for g, joints in spec.groups.items() for j in joints}
    feet = set(tree.path_links(spec.keypoints["left_foot"])) | set(tree.path_links(spec.keypoints["right_foot"]))
    left_leg = set(tree.ancestors(spec.keypoints["left_foot"]))
    waist_above_feet = any(group_of.get(j) == "waist" for j in left_leg)
    out: dict[str, str] = {}
    for link in tree.links:
        group = next((group_of[j] for j in tree.ancestors(link) if j in group_of), None)
        if group is None:
            out[link] = "torso" if waist_above_feet else "pelvis"
        elif group == "legs":
            out[link] = (
                "left_leg"
                if any(j in left_leg for j in tree.ancestors(link) if group_of.get(j) == "legs")
                else "right_leg"
            )
        elif group == "waist":
            out[link] = "pelvis" if link in feet else "torso"
        else:
            out[link] = group  # one of ARM_AND_HEAD_GROUPS
    for side in ("left", "right"):
        palm = palm_link(tree, spec.groups[f"{side}_hand"])
        if palm is not None:
            for link in tree.subtree(palm):
                out[link] = f"{side}_hand"
    return out
