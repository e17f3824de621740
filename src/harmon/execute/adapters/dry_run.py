"""``dry-run`` backend: checks what would be sent and logs it, without a robot.

Every upper-body target is checked against the joint position limits, and against the velocity
and acceleration limits by finite differences with the previous targets, using the timestamps of
the stream; every walking command against the locomotion limits; the timestamps against the
control period. The log (JSON lines, one per tick plus a summary line) goes to ``log_path``.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import TextIO

import numpy as np

from harmon.execute.adapters.base import RobotAdapter
from harmon.execute.locomotion import LocomotionLimits
from harmon.execute.plan import ExecutionPlan
from harmon.execute.safety import REL_TOL, JointLimits
from harmon.robots.model import RobotModel

log = logging.getLogger(__name__)

TIMING_TOL = 1e-6  # [s] allowed deviation of a timestamp step from the control period


LOG_FILE = "dry_run.jsonl"


class DryRunAdapter(RobotAdapter):
    name = "dry-run"
    realtime = False  # nothing to keep pace with; ``realtime=True`` measures how late ticks would be
    log_file = LOG_FILE

    def __init__(self, limits: JointLimits, locomotion: LocomotionLimits, rate: float, log_path: Path | None) -> None:
        super().__init__(limits.names, rate)
        self.limits = limits
        self.locomotion = locomotion
        self.log_path = log_path
        self._fh: TextIO | None = None
        self._history: list[tuple[float, np.ndarray]] = []
        self._last_cmd_t: float | None = None
        self._pending: dict = {}
        self.problems: list[str] = []
        self.ticks = 0
        self.commands = 0
        self.stopped = False

    def connect(self) -> None:
        if self.log_path is not None:
            self._fh = open(self.log_path, "w")  # noqa: SIM115 - closed by disconnect()
        self._connected = True

    def _flag(self, what: str) -> None:
        if len(self.problems) < 100:
            self.problems.append(what)
        log.warning("dry-run: %s", what)

    def send_upper_body(self, t: float, positions: np.ndarray) -> None:
        self._require_connected()
        q = np.asarray(positions, dtype=np.float64)
        lim = self.limits
        if q.shape != (len(lim.names),):
            self._flag(f"t={t:.3f}s: {q.shape} targets for {len(lim.names)} joints")
            return
        slack = REL_TOL * np.maximum(lim.upper - lim.lower, 1.0)
        for j in np.flatnonzero((q < lim.lower - slack) | (q > lim.upper + slack)):
            self._flag(f"t={t:.3f}s: {lim.names[j]} at {q[j]:.4f} rad outside [{lim.lower[j]:.4f}, {lim.upper[j]:.4f}]")
        if self._history:
            t1, q1 = self._history[-1]
            dt = t - t1
            if abs(dt - 1.0 / self.rate) > TIMING_TOL:
                self._flag(
                    f"t={t:.3f}s: target {dt * 1000:.3f} ms after the previous one, expected {1000 / self.rate:.3f} ms"
                )
            if dt > 0:
                vel = (q - q1) / dt
                for j in np.flatnonzero(np.abs(vel) > lim.velocity * (1 + REL_TOL) + REL_TOL):
                    self._flag(f"t={t:.3f}s: {lim.names[j]} moves at {vel[j]:.3f} rad/s, limit {lim.velocity[j]:.3f}")
                if len(self._history) > 1:
                    t0, q0 = self._history[-2]
                    acc = (vel - (q1 - q0) / (t1 - t0)) / dt
                    for j in np.flatnonzero(np.abs(acc) > lim.acceleration * (1 + REL_TOL) + REL_TOL):
                        self._flag(
                            f"t={t:.3f}s: {lim.names[j]} accelerates at {acc[j]:.2f} rad/s^2, limit {lim.acceleration[j]:.2f}"
                        )
        self._history = [*self._history[-1:], (t, q)]
        self.ticks += 1
        self._pending["t"] = round(t, 6)
        self._pending["upper_body"] = [round(float(v), 6) for v in q]
        self._flush_if_complete()

    def send_locomotion(self, t: float, vx: float, vy: float, yaw_rate: float) -> None:
        self._require_connected()
        lim = self.locomotion
        eps = 1e-9
        if not (
            -lim.vx_backward - eps <= vx <= lim.vx_forward + eps
            and abs(vy) <= lim.vy + eps
            and abs(yaw_rate) <= lim.yaw_rate + eps
        ):
            self._flag(f"t={t:.3f}s: walking command ({vx:.3f}, {vy:.3f}, {yaw_rate:.3f}) outside the limits")
        if self._last_cmd_t is not None and abs(t - self._last_cmd_t - 1.0 / self.rate) > TIMING_TOL:
            self._flag(f"t={t:.3f}s: walking command {1000 * (t - self._last_cmd_t):.3f} ms after the previous one")
        self._last_cmd_t = t
        self.commands += 1
        self._pending["t"] = round(t, 6)
        self._pending["locomotion"] = [round(float(vx), 6), round(float(vy), 6), round(float(yaw_rate), 6)]
        self._flush_if_complete()

    def _flush_if_complete(self) -> None:
        if "upper_body" in self._pending and "locomotion" in self._pending:
            if self._fh is not None:
                self._fh.write(json.dumps(self._pending) + "\n")
            self._pending = {}

    def stop(self) -> None:
        self._require_connected()
        self.stopped = True
        if self._fh is not None:
            self._fh.write(json.dumps({"stop": True, "locomotion": [0.0, 0.0, 0.0]}) + "\n")

    def disconnect(self) -> None:
        if self._fh is not None:
            self._fh.write(json.dumps({"summary": self.summary()}) + "\n")
            self._fh.close()
            self._fh = None
        self._connected = False

    def summary(self) -> dict:
        return {
            "backend": self.name,
            "rate_hz": self.rate,
            "upper_body_ticks": self.ticks,
            "locomotion_commands": self.commands,
            "joints": len(self.joint_names),
            "problems": len(self.problems),
            "first_problems": self.problems[:10],
            "stopped": self.stopped,
            "log": self.log_path.name if self.log_path else None,
        }


def create(plan: ExecutionPlan, robot: RobotModel, log_dir: Path | None = None) -> DryRunAdapter:
    """The ``dry-run`` entry of :data:`harmon.execute.adapters.ADAPTERS`: limits from ``plan`` (the robot's)."""
    limits = plan.limits.subset(plan.upper_body.joint_names)
    log_path = Path(log_dir) / LOG_FILE if log_dir is not None else None
    return DryRunAdapter(limits, plan.locomotion.limits, plan.rate, log_path)
