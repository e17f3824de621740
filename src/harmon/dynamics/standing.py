"""The robot standing at its zero pose: body weight and the height of its centre of mass."""

from __future__ import annotations

from functools import cache

import numpy as np
import pinocchio as pin

from harmon.robots.model import RobotModel
from harmon.robots.soles import lowest_point

GRAVITY = 9.81  # [m/s^2]


@cache
def _standing(identity: str, robot: RobotModel) -> tuple[float, float]:
    q = robot.to_q(np.zeros(3), np.array([1.0, 0.0, 0.0, 0.0]), robot.neutral_joint_pos())
    feet = list(robot.spec.foot_frames)
    pos, rot = robot.frame_placements(q, feet)
    floor = min(float(lowest_point(robot, f, pos[:, k], rot[:, k])[0]) for k, f in enumerate(feet))
    data = robot.model.createData()
    com = pin.centerOfMass(robot.model, data, q)
    return float(pin.computeTotalMass(robot.model)), float(com[2] - floor)


def body_weight(robot: RobotModel) -> float:
    """[N] the robot's weight (URDF masses)."""
    return _standing(robot.identity, robot)[0] * GRAVITY


def standing_com_height(robot: RobotModel) -> float:
    """[m] height of the centre of mass above the soles at the zero pose."""
    return _standing(robot.identity, robot)[1]


__all__ = ["body_weight", "standing_com_height"]
