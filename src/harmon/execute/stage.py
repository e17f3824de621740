"""``execute_motion``: the execution stage, from a robot motion to ``OUT/execute/``.

Plan (one clock, walking commands, enveloped joint targets) -> self-collision check -> balance
while standing -> optional MuJoCo simulation (the robot on its own feet under the whole-body
controller, or kinematic playback with ``base="welded"``) with ``sim/motion.npz`` and a video ->
exports -> stream to a robot backend (``dry-run`` by default, or ``grx``) -> ``report.json``.
The folder ``OUT/execute`` appears whole or not at all.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from harmon.errors import InputError
from harmon.execute.adapters import ADAPTERS, RobotAdapter, make_adapter, stream_plan
from harmon.execute.balance import balance_report
from harmon.execute.collisions import CollisionReport, check_self_collisions
from harmon.execute.config import MAX_RATE, MIN_RATE  # [Hz] control rates accepted
from harmon.execute.exporters import export_plan
from harmon.execute.physics import PhysicsResult, simulate_physics
from harmon.execute.physics.run import resample
from harmon.execute.plan import ExecutionPlan, PlanConfig, plan_execution
from harmon.execute.simulate import SimConfig, SimResult, simulate_plan
from harmon.io.atomic import atomic_output_dir
from harmon.io.config import CONFIG_FILE, write_config
from harmon.io.motion_file import save_robot_motion
from harmon.io.report import Report
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

EXECUTE_DIR = "execute"
REPORT_FILE = "report.json"
SIM_DIR = "sim"
SIM_MOTION = "motion.npz"  # in SIM_DIR: the simulated motion at the motion's fps

Progress = Callable[[str, int, int], None]  # (stage, done, total)


@dataclass(frozen=True)
class ExecuteResult:
    out_dir: Path  # OUT/execute
    plan: ExecutionPlan
    collisions: CollisionReport
    simulation: SimResult | PhysicsResult | None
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


def check_options(backend: str, rate: float) -> None:
    """Refuse an unknown robot backend or a control rate out of range, before any work."""
    ADAPTERS.check(backend)
    if not (np.isfinite(rate) and MIN_RATE <= rate <= MAX_RATE):
        raise InputError("--rate", f"control rate must be between {MIN_RATE:g} and {MAX_RATE:g} Hz, got {rate}")


def execute_motion(
    motion: RobotMotion,
    out_dir: Path,
    *,
    robot: RobotModel,
    rate: float = 50.0,
    sim: bool = False,
    backend: str = "dry-run",
    video: bool = True,
    backend_options: dict | None = None,
    realtime: bool | None = None,
    config: PlanConfig | None = None,
    progress: Progress | None = None,
    force: bool = False,
    sim_config: SimConfig | None = None,
) -> ExecuteResult:
    """Run the execution stage on ``motion`` of ``robot``; writes ``out_dir/execute/`` (see the module docstring).

    ``realtime``: pace the stream on the wall clock (default: as the backend declares, i.e. for
    hardware; the dry-run backend paced also measures how late each tick was sent).
    """
    check_options(backend, rate)
    sim_config = sim_config or SimConfig()
    options = backend_options or {}
    settings = dict(rate=rate, sim=sim, sim_base=sim_config.base, backend=backend, video=video, backend_options=options)
    config = replace(config or PlanConfig(), rate=float(rate))
    if backend == "grx":
        from harmon.execute.adapters.grx import streamed_joints

        streamed_joints(robot.spec)  # the grx backend drives a GR1 only: refuse before any work
    report = _start_report(robot.spec.name, motion)
    step = _Steps(progress)
    plan = _plan(report, motion, robot, config)
    step()
    executed = plan.whole_body_motion(text=motion.text, source=motion.source)
    final = Path(out_dir) / EXECUTE_DIR
    with atomic_output_dir(final, force=force) as tmp:
        adapter = make_adapter(backend, plan, robot, log_dir=tmp, **(backend_options or {}))
        adapter.check_plan(plan)
        collisions = _checks(report, robot, executed, plan)
        step()
        simulation = _simulate(report, plan, robot, tmp, video, sim_config, motion.fps) if sim else None
        step()
        with report.stage("export"):
            files = export_plan(plan, robot, tmp)
        step()
        _stream(report, adapter, plan, adapter.realtime if realtime is None else realtime)
        step()
        report.set("exports", _exports_summary(plan, files))
        report.write(tmp / REPORT_FILE)
        write_config(tmp, "execute", {"source": motion.source, **settings, "plan": config})
        written = _written(final, files, adapter, simulation)
    if simulation is not None and simulation.video is not None:
        simulation = replace(simulation, video=final / SIM_DIR / simulation.video.name)
    return ExecuteResult(final, plan, collisions, simulation, written, report.to_dict())


class _Steps:
    """Reports ``execute`` progress after each of the five steps."""

    def __init__(self, progress: Progress | None) -> None:
        self.progress, self.done = progress, 0

    def __call__(self) -> None:
        self.done += 1
        if self.progress:
            self.progress("execute", self.done, 5)


def _start_report(robot: str, motion: RobotMotion) -> Report:
    report = Report()
    report.set("robot", robot)
    report.set(
        "source_motion",
        {"frames": motion.num_frames, "fps": motion.fps, "duration_s": round(motion.duration, 4), "text": motion.text},
    )
    return report


def _plan(report: Report, motion: RobotMotion, robot: RobotModel, config: PlanConfig) -> ExecutionPlan:
    with report.stage("plan"):
        plan = plan_execution(motion, robot, config)
    report.set("rate_hz", plan.rate)
    report.set("locomotion", _locomotion_summary(plan))
    report.set("safety", plan.safety_report())
    return plan


def _checks(report: Report, robot: RobotModel, executed: RobotMotion, plan: ExecutionPlan) -> CollisionReport:
    """Self-collisions and standing balance of the motion as it will be executed."""
    with report.stage("collisions"):
        collisions = check_self_collisions(executed, robot)
    report.set("self_collisions", collisions.summary())
    with report.stage("balance"):
        report.set("balance", balance_report(robot, executed, plan.locomotion.segments))
    return collisions


def _simulate(
    report: Report, plan: ExecutionPlan, robot: RobotModel, tmp: Path, video: bool, config: SimConfig, fps: float
) -> SimResult | PhysicsResult:
    """The simulation of ``config.base``; writes ``sim/``: the simulated motion at ``fps`` (what
    ``harmon export --source sim`` reads) and the video."""
    folder = tmp / SIM_DIR
    with report.stage("simulate"):
        if config.base == "welded":
            welded = simulate_plan(plan, robot, out_dir=folder, config=config, video=video)
            report.set("simulation", welded.summary())
            summary: dict = {"base": "welded", "outcome": "kinematic playback: the root link follows the planned path"}
            result: SimResult | PhysicsResult = welded
            motion = welded.motion
        else:
            physics = simulate_physics(plan, robot, config=config.physics)
            motion, summary = physics.motion, dict(physics.report)
            if video:
                from harmon.render import render_motion

                rendered = render_motion(motion, folder, robot=robot, fps=config.video_fps, size=config.video_size)
                physics = replace(physics, video=rendered.video)
            result = physics
        folder.mkdir(parents=True, exist_ok=True)
        save_robot_motion(replace(resample(motion, fps), text=plan_text(report)), folder / SIM_MOTION, robot.record)
    summary["motion"] = f"{SIM_DIR}/{SIM_MOTION}"
    summary["video"] = f"{SIM_DIR}/{result.video.name}" if result.video else None
    report.set("sim", summary)
    return result


def plan_text(report: Report) -> str:
    """The source motion's text (kept in the simulated motion)."""
    return str(report.sections.get("source_motion", {}).get("text", ""))


def _stream(report: Report, adapter: RobotAdapter, plan: ExecutionPlan, paced: bool) -> None:
    with report.stage("stream"):
        with adapter:
            stats = stream_plan(adapter, plan, realtime=paced)
        report.set("backend", {**adapter.summary(), "stream": stats.as_dict()})


def _exports_summary(plan: ExecutionPlan, files: dict[str, Path]) -> dict:
    return {
        "files": {k: p.name for k, p in files.items()},
        "joint_order": list(plan.joints.joint_names),
        "upper_body_joints": list(plan.upper_body.joint_names),
        "motion_csv_fps": plan.rate,
        "motion_csv_columns": ["x", "y", "z", "qx", "qy", "qz", "qw", *plan.joints.joint_names],
    }


def _written(
    final: Path, files: dict[str, Path], adapter: RobotAdapter, simulation: SimResult | PhysicsResult | None
) -> dict[str, Path]:
    """Where the files will be once the temporary folder became ``final``."""
    written = {k: final / p.name for k, p in files.items()}
    written["report"] = final / REPORT_FILE
    written["config"] = final / CONFIG_FILE
    if simulation is not None:
        written["sim_motion"] = final / SIM_DIR / SIM_MOTION
    if adapter.log_file:
        written[f"{adapter.name.replace('-', '_')}_log"] = final / adapter.log_file
    if simulation is not None and simulation.video is not None:
        written["sim_video"] = final / SIM_DIR / simulation.video.name
    return written
