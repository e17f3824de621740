"""The two legs as the controller sees them: six joints from the root link to each foot.

A robot the whole-body controller cannot drive (a leg with another joint count, a foot link not
below the root) is refused with :class:`UnsupportedRobotError`, one line naming the robot and why.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from harmon.errors import InputError
from harmon.robots.model import RobotModel

LEG_JOINTS = 6
SIDES = ("left", "right")


class UnsupportedRobotError(InputError):
    """The physics simulation cannot drive this robot: ``problem`` says why."""

    def __init__(self, robot: str, problem: str) -> None:
        super().__init__(robot, f"the physics simulation cannot drive this robot: {problem}")


@dataclass(frozen=True)
class Ankle:
    """An ankle joint as a moment the foot can push the floor with."""

    joint: str
    axis: str  # "pitch" (about the foot's y) or "roll" (about its x)
    origin: np.ndarray  # (3,) [m] joint position in the foot link frame
    effort: float  # [N m] URDF effort limit


@dataclass(frozen=True)
class Leg:
    side: str  # "left" | "right"
    foot: str  # foot link (the spec's foot keypoint)
    joints: tuple[str, ...]  # six joints, root to foot
    ankles: tuple[Ankle, ...]  # of the last two joints, those that pitch or roll the foot


def legs_of(robot: RobotModel) -> tuple[Leg, Leg]:
    """Left and right leg of ``robot``, or :class:`UnsupportedRobotError`."""
    model = robot.model
    legs_group = set(robot.spec.groups["legs"])
    out = []
    for side, foot in zip(SIDES, robot.spec.foot_frames, strict=True):
        joint = model.frames[robot.frame_id(foot)].parentJoint
        chain: list[str] = []
        while joint > 1:  # joint 1 is the free flyer
            chain.append(model.names[joint])
            joint = model.parents[joint]
        chain.reverse()
        if len(chain) != LEG_JOINTS or not set(chain) <= legs_group:
            raise UnsupportedRobotError(
                robot.spec.name,
                f"the {side} leg has {len(chain)} joints from {robot.spec.root_frame} to {foot} "
                f"({', '.join(chain) or 'none'}); the controller needs {LEG_JOINTS}, all in groups.legs",
            )
        out.append(Leg(side, foot, tuple(chain), _ankles(robot, foot, chain[-2:])))
    return out[0], out[1]


def _ankles(robot: RobotModel, foot: str, joints: list[str]) -> tuple[Ankle, ...]:
    """The ankle joints among ``joints`` whose axis lies along the foot's x (roll) or y (pitch)."""
    model, data = robot.model, robot.data
    q = pin.neutral(model)
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    foot_pose = data.oMf[robot.frame_id(foot)]
    out = []
    for name in joints:
        jid = model.getJointId(name)
        placement = foot_pose.inverse() * data.oMi[jid]  # joint frame in the foot frame
        axis = placement.rotation @ joint_axis(model, jid)
        kind = "roll" if abs(axis[0]) > 0.9 else "pitch" if abs(axis[1]) > 0.9 else None
        if kind is not None:
            effort = float(model.effortLimit[model.joints[jid].idx_v])
            out.append(Ankle(name, kind, placement.translation.copy(), effort))
    return tuple(out)


def joint_axis(model: pin.Model, jid: int) -> np.ndarray:
    """(3,) unit axis of a revolute joint in its own frame."""
    joint = model.joints[jid]
    short = joint.shortname()
    for letter, axis in (("X", (1.0, 0.0, 0.0)), ("Y", (0.0, 1.0, 0.0)), ("Z", (0.0, 0.0, 1.0))):
        if short.endswith(letter) and "Unaligned" not in short:
            return np.array(axis)
    return np.asarray(joint.extract().axis, dtype=float)  # JointModelRevoluteUnaligned
