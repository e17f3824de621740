"""The robot's body for dynamics: the full model with the fingers (and mimic joints) locked.

Fingers weigh grams and retargeting leaves them at zero, so locking them changes no metric beyond
rounding while Pinocchio's passes get faster (34 joints instead of 56 on the GR1). ``q`` maps a
robot motion to the body's configurations and ``joint_pos`` writes the body's joints back.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import pinocchio as pin

from harmon.geometry import wxyz_to_xyzw
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

BODY_GROUPS = ("legs", "waist", "head", "left_arm", "right_arm")


@dataclass(frozen=True, eq=False)  # one per robot, compared and hashed by identity
class Body:
    robot: RobotModel
    model: pin.Model
    joint_names: tuple[str, ...]  # the body's joints, in its configuration order after the base
    columns: np.ndarray  # (J_body,) their columns in the robot's joint matrix

    def q(self, motion: RobotMotion) -> np.ndarray:
        """(T, nq) body configurations of ``motion``."""
        q = np.empty((motion.num_frames, self.model.nq))
        q[:, :3] = motion.root_pos
        q[:, 3:7] = wxyz_to_xyzw(motion.root_quat)
        q[:, 7:] = self.robot.reorder(motion)[:, self.columns]
        return q

    def joint_pos(self, motion: RobotMotion, q: np.ndarray) -> np.ndarray:
        """(T, J) the joint matrix of ``motion`` with the body's joints from ``q`` (T, nq)."""
        out = np.array(self.robot.reorder(motion), copy=True)
        out[:, self.columns] = q[:, 7:]
        return out

    def frame_id(self, frame: str) -> int:
        return int(self.model.getFrameId(frame))


@cache
def _body(identity: str, robot: RobotModel) -> Body:
    full = robot.model
    body = {n for g in BODY_GROUPS for n in robot.spec.groups[g]}
    locked = [full.getJointId(n) for n in robot.joint_names if n in robot.mimic_joints or n not in body]
    model = pin.buildReducedModel(full, locked, pin.neutral(full))
    names = tuple(model.names[i] for i in range(2, model.njoints))
    return Body(robot, model, names, robot.indices(names))


def body_of(robot: RobotModel) -> Body:
    """The body model of ``robot`` (built once per robot)."""
    return _body(robot.identity, robot)


__all__ = ["BODY_GROUPS", "Body", "body_of"]
