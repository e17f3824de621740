"""Robots as data (``specs/*.toml`` or a user's spec file) and their kinematic models."""

from harmon.robots.model import RobotModel, load_robot
from harmon.robots.registry import available, get_spec, is_spec_path, read_spec
from harmon.robots.spec import RobotSpec, SpecError

__all__ = ["RobotModel", "RobotSpec", "SpecError", "available", "get_spec", "is_spec_path", "load_robot", "read_spec"]
