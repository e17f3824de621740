"""Robot backends for the execution stage, by name: ``dry-run`` and ``grx`` (optional extra).

Each backend module has a ``create(plan, robot, log_dir, **options)`` factory; a backend declares what
it does as class attributes (``realtime``: paced on the wall clock by default; ``log_file``: the
file it writes into ``log_dir``), so the stage never asks for a backend by name.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from harmon.choices import BackendName
from harmon.execute.adapters.base import AdapterError, DeviceNotConnectedError, RobotAdapter, UnsupportedCommandError
from harmon.execute.adapters.player import StreamStats, stream_plan
from harmon.execute.plan import ExecutionPlan
from harmon.registry import Registry
from harmon.robots.model import RobotModel

ADAPTERS: Registry[Any] = Registry(
    "robot backend",
    {
        "dry-run": "harmon.execute.adapters.dry_run:create",
        "grx": "harmon.execute.adapters.grx:create",
    },
)
BACKENDS: tuple[str, ...] = tuple(ADAPTERS)
DRY_RUN_LOG = "dry_run.jsonl"  # the dry-run backend's log_file

__all__ = [
    "ADAPTERS",
    "BACKENDS",
    "AdapterError",
    "BackendName",
    "DeviceNotConnectedError",
    "RobotAdapter",
    "StreamStats",
    "UnsupportedCommandError",
    "make_adapter",
    "stream_plan",
]


def make_adapter(
    backend: str, plan: ExecutionPlan, robot: RobotModel, *, log_dir: Path | None = None, **options: Any
) -> RobotAdapter:
    """The adapter named ``backend`` for ``plan`` of ``robot`` (not yet connected).

    ``dry-run``: logs into ``log_dir/dry_run.jsonl``. ``grx``: Fourier's GRx client over Zenoh, GR1
    only; options ``server_ip`` and ``namespace`` (needs the ``grx`` extra).
    """
    return ADAPTERS.create(backend, plan, robot, log_dir, **options)
