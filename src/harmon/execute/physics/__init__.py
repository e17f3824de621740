"""Execution in physics: the robot on a free base, standing on the floor under joint torques from a
whole-body controller (placo's task-space inverse dynamics), walking from the locomotion commands
through placo's walking pattern generator (``harmon execute --sim``, the default ``--sim-base free``).

Entry point: :func:`simulate_physics`.
"""

from harmon.execute.physics.config import PhysicsConfig, Push
from harmon.execute.physics.legs import UnsupportedRobotError
from harmon.execute.physics.run import PhysicsResult, simulate_physics

__all__ = ["PhysicsConfig", "PhysicsResult", "Push", "UnsupportedRobotError", "simulate_physics"]
