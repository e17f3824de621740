"""Execution on the robot: walking commands and upper-body targets apart, a safety envelope,
a self-collision check, a MuJoCo simulation, exports for tracking policies and robot adapters.

Entry point: :func:`execute_motion` (``harmon execute``, ``harmon generate --execute``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.lazy import lazy_exports

if TYPE_CHECKING:
    from harmon.execute.plan import ExecutionPlan, PlanConfig, plan_execution
    from harmon.execute.stage import ExecuteResult, execute_motion

_EXPORTS = {
    "ExecutionPlan": "harmon.execute.plan",
    "PlanConfig": "harmon.execute.plan",
    "plan_execution": "harmon.execute.plan",
    "ExecuteResult": "harmon.execute.stage",
    "execute_motion": "harmon.execute.stage",
}
__getattr__ = lazy_exports(__name__, _EXPORTS)

__all__ = ["ExecuteResult", "ExecutionPlan", "PlanConfig", "execute_motion", "plan_execution"]
