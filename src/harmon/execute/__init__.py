"""Execution on the robot: walking commands and upper-body targets apart, a safety envelope,
a self-collision check, a MuJoCo simulation, exports for tracking policies and robot adapters.

Entry point: :func:`execute_motion` (``harmon execute``, ``harmon generate --execute``).
"""

from harmon.execute.plan import ExecutionPlan, PlanConfig, plan_execution
from harmon.execute.stage import ExecuteResult, execute_motion

__all__ = ["ExecuteResult", "ExecutionPlan", "PlanConfig", "execute_motion", "plan_execution"]
