"""Robots as data (``specs/*.toml``) and their kinematic models."""

from harmon.robots.model import RobotModel, load_robot
from harmon.robots.registry import RobotSpec, available, get_spec

__all__ = ["RobotModel", "RobotSpec", "available", "get_spec", "load_robot"]
