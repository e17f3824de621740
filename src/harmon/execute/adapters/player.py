"""Streaming a plan to an adapter, tick by tick, optionally paced on the wall clock."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from harmon.execute.adapters.base import RobotAdapter
from harmon.execute.plan import ExecutionPlan


@dataclass(frozen=True)
class StreamStats:
    ticks: int
    realtime: bool
    late_ticks: int  # ticks sent more than one control period after their time (realtime only)
    max_lateness_ms: float  # [ms] worst delay behind the schedule (realtime only)
    seconds: float  # [s] wall time of the stream

    def as_dict(self) -> dict:
        return {
            "ticks": self.ticks,
            "realtime": self.realtime,
            "late_ticks": self.late_ticks,
            "max_lateness_ms": round(self.max_lateness_ms, 3),
            "seconds": round(self.seconds, 3),
        }


def stream_plan(
    adapter: RobotAdapter,
    plan: ExecutionPlan,
    *,
    realtime: bool = False,
    progress: Callable[[int, int], None] | None = None,
) -> StreamStats:
    """Send every tick of ``plan`` to a connected ``adapter``: upper-body targets, then walking command."""
    targets = plan.upper_body.select(adapter.joint_names).targets
    commands = plan.locomotion.commands
    n, period = len(targets), 1.0 / plan.rate
    lateness = np.zeros(n)
    start = time.perf_counter()
    for k in range(n):
        t = k * period
        if realtime:
            wait = start + t - time.perf_counter()
            if wait > 0:
                time.sleep(wait)
            lateness[k] = max(time.perf_counter() - (start + t), 0.0)
        adapter.send_upper_body(t, targets[k])
        adapter.send_locomotion(t, *(float(c) for c in commands[k]))
        if progress and (k % 25 == 0 or k == n - 1):
            progress(k + 1, n)
    late = int(np.count_nonzero(lateness > period)) if realtime else 0
    return StreamStats(n, realtime, late, float(lateness.max(initial=0.0) * 1000), time.perf_counter() - start)
