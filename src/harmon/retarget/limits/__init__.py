"""The IK's limits, pink's ``Limit`` made stateless: each maps the current kinematics and the
frame's starting configuration to linear inequalities ``G dq <= h`` on the tangent displacement."""

from harmon.retarget.limits.base import BoxLimit, Limit
from harmon.retarget.limits.configuration import ConfigurationLimit
from harmon.retarget.limits.floor import FloorLimit
from harmon.retarget.limits.velocity import FrameVelocityLimit

__all__ = ["BoxLimit", "ConfigurationLimit", "FloorLimit", "FrameVelocityLimit", "Limit"]
