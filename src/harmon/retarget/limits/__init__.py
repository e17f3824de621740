"""The IK's limits, pink's ``Limit`` made stateless: each maps the current kinematics and the frame
(``FrameContext``: its start configuration, time step and targets) to linear inequalities
``G dq <= h`` on the tangent displacement, a box limit to bounds on some coordinates."""

from harmon.retarget.limits.acceleration import FrameAccelerationLimit
from harmon.retarget.limits.base import BoxLimit, Limit
from harmon.retarget.limits.configuration import ConfigurationLimit
from harmon.retarget.limits.floor import FloorLimit
from harmon.retarget.limits.self_collision import SelfCollisionLimit
from harmon.retarget.limits.velocity import FrameVelocityLimit

__all__ = [
    "BoxLimit",
    "ConfigurationLimit",
    "FloorLimit",
    "FrameAccelerationLimit",
    "FrameVelocityLimit",
    "Limit",
    "SelfCollisionLimit",
]
