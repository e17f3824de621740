"""``execute_motion``: the execution stage, from a robot motion to ``OUT/execute/``.

Plan (one clock, walking commands, enveloped joint targets) -> self-collision check -> balance
while standing -> optional MuJoCo simulation with a video -> exports -> stream to a robot backend
(``dry-run`` by default, or ``grx``) -> ``report.json``. The folder ``OUT/execute`` appears whole or not at all.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from harmon.errors import InputError, UnknownNameError
from harmon.execute.adapters import BACKENDS, DRY_RUN_LOG, make_adapter, stream_plan
from harmon.execute.balance import balance_report
from harmon.execute.collisions import CollisionReport, check_self_collisions
from harmon.execute.exporters import export_plan
from harmon.execute.plan import ExecutionPlan, PlanConfig, plan_execution
from harmon.execute.simulate import SimResult, simulate_plan
from harmon.io.atomic import atomic_output_dir
from harmon.io.report import Report
from harmon.robots.model import load_robot
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

EXECUTE_DIR = "execute"
REPORT_FILE = "report.json"
SIM_DIR = "sim"

Progress = Callable[[str, int, int], None]  # (stage, done, total)


@dataclass(frozen=True)
class ExecuteResult:
    out_dir: Path  # OUT/execute
    plan: ExecutionPlan
    collisions: CollisionReport
    simulation: SimResult | None
    files: dict[str, Path]
    report: dict

    @property
    def path_error(self) -> tuple[float, float]:
        """Worst gap between the integrated commands and the pelvis path: [m], [deg]."""
        return self.plan.locomotion.path_error()


def _locomotion_summary(plan: ExecutionPlan) -> dict:
    loco = plan.locomotion
    pos, yaw = loco.path_error()
    cmd = np.abs(loco.commands)
    final = loco.integrate()[-1] - loco.target[-1]
    return {
        "segments": [s.as_dict() for s in loco.segments],
        "walk_s": round(sum(s.end - s.start + 1 / plan.rate for s in loco.segments if s.mode == "walk"), 3),
        "path_error_max_cm": round(100 * pos, 2),
        "heading_error_max_deg": round(yaw, 2),
        "final_error_cm": round(100 * float(np.hypot(*final[:2])), 2),
        "max_command": {
            "vx": round(float(cmd[:, 0].max()), 4),
            "vy": round(float(cmd[:, 1].max()), 4),
            "yaw_rate": round(float(cmd[:, 2].max()), 4),
        },
        "limits": loco.limits.as_dict(),
    }


def execute_motion(
    motion: RobotMotion,
    out_dir: Path,
    *,
    rate: float = 50.0,
    sim: bool = False,
    backend: str = "dry-run",
    video: bool = True,
    backend_options: dict | None = None,
    realtime: bool | None = None,
    config: PlanConfig | None = None,
    progress: Progress | None = None,
) -> ExecuteResult:
    """Run the execution stage on ``motion``; writes ``out_dir/execute/`` (see the module docstring).

    ``realtime``: pace the stream on the wall clock (default: only for hardware backends; the
    dry-run backend then also measures how late each tick was sent).
    """
    if backend not in BACKENDS:
        raise UnknownNameError("robot backend", backend, BACKENDS)
    if not (np.isfinite(rate) and 1.0 <= rate <= 1000.0):
        raise InputError("--rate", f"control rate must be between 1 and 1000 Hz, got {rate}")
    config = replace(config or PlanConfig(), rate=float(rate))
    robot = load_robot(motion.robot)
    if backend == "grx":
        from harmon.execute.adapters.grx import streamed_joints

        streamed_joints(robot.spec)  # the grx backend drives a GR1 only: refuse before any work
    report = Report()
    report.set("robot", robot.spec.name)
    report.set(
        "source_motion",
        {"frames": motion.num_frames, "fps": motion.fps, "duration_s": round(motion.duration, 4), "text": motion.text},
    )

    def step(done: int) -> None:
        if progress:
            progress("execute", done, 5)

    with report.stage("plan"):
        plan = plan_execution(motion, robot, config)
    step(1)
    report.set("rate_hz", plan.rate)
    report.set("locomotion", _locomotion_summary(plan))
    report.set("safety", plan.safety_report())
    executed = plan.whole_body_motion(text=motion.text, source=motion.source)
    final = Path(out_dir) / EXECUTE_DIR
    with atomic_output_dir(final) as tmp:
        adapter = make_adapter(backend, plan, log_dir=tmp, **(backend_options or {}))
        adapter.check_plan(plan)
        with report.stage("collisions"):
            collisions = check_self_collisions(executed)
        report.set("self_collisions", collisions.summary())
        with report.stage("balance"):
            report.set("balance", balance_report(robot, executed, plan.locomotion.segments))
        step(2)
        simulation = None
        if sim:
            with report.stage("simulate"):
                simulation = simulate_plan(plan, robot, out_dir=tmp / SIM_DIR, video=video)
            report.set("simulation", simulation.summary())
        step(3)
        with report.stage("export"):
            files = export_plan(plan, robot, tmp)
        step(4)
        with report.stage("stream"):
            with adapter:
                paced = backend != "dry-run" if realtime is None else realtime
                stats = stream_plan(adapter, plan, realtime=paced)
            report.set("backend", {**adapter.summary(), "stream": stats.as_dict()})
        step(5)
        report.set(
            "exports",
            {
                "files": {k: p.name for k, p in files.items()},
                "joint_order": list(plan.joints.joint_names),
                "upper_body_joints": list(plan.upper_body.joint_names),
                "motion_csv_fps": plan.rate,
                "motion_csv_columns": ["x", "y", "z", "qx", "qy", "qz", "qw", *plan.joints.joint_names],
            },
        )
        report.write(tmp / REPORT_FILE)
        written = {k: final / p.name for k, p in files.items()}
        written["report"] = final / REPORT_FILE
        if backend == "dry-run":
            written["dry_run_log"] = final / DRY_RUN_LOG
        if sim and simulation is not None and simulation.video is not None:
            written["sim_video"] = final / SIM_DIR / simulation.video.name
    if simulation is not None and simulation.video is not None:
        simulation = replace(simulation, video=final / SIM_DIR / simulation.video.name)
    return ExecuteResult(final, plan, collisions, simulation, written, report.to_dict())
