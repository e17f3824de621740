"""Robot backends for the execution stage, by name: ``dry-run`` and ``grx`` (optional extra)."""

from __future__ import annotations

from pathlib import Path

from harmon.errors import UnknownNameError
from harmon.execute.adapters.base import AdapterError, DeviceNotConnectedError, RobotAdapter, UnsupportedCommandError
from harmon.execute.adapters.player import StreamStats, stream_plan
from harmon.execute.plan import ExecutionPlan

BACKENDS: tuple[str, ...] = ("dry-run", "grx")
DRY_RUN_LOG = "dry_run.jsonl"

__all__ = [
    "BACKENDS",
    "AdapterError",
    "DeviceNotConnectedError",
    "RobotAdapter",
    "StreamStats",
    "UnsupportedCommandError",
    "make_adapter",
    "stream_plan",
]


def make_adapter(backend: str, plan: ExecutionPlan, *, log_dir: Path | None = None, **options) -> RobotAdapter:
    """The adapter named ``backend`` for ``plan`` (not yet connected).

    ``dry-run``: logs into ``log_dir/dry_run.jsonl``. ``grx``: Fourier's GRx client over Zenoh, GR1
    only; options ``server_ip`` and ``namespace`` (needs the ``grx`` extra).
    """
    if backend == "dry-run":
        from harmon.execute.adapters.dry_run import DryRunAdapter

        limits = plan.limits.subset(plan.upper_body.joint_names)
        log_path = Path(log_dir) / DRY_RUN_LOG if log_dir is not None else None
        return DryRunAdapter(limits, plan.locomotion.limits, plan.rate, log_path)
    if backend == "grx":
        from harmon.execute.adapters.grx import GrxAdapter, streamed_joints
        from harmon.robots import get_spec

        return GrxAdapter(plan.rate, streamed_joints(get_spec(plan.robot)), **options)
    raise UnknownNameError("robot backend", backend, BACKENDS)
