"""``simulate_physics``: a plan run on the robot's own feet, its report, motion and video."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.physics.control_model import ControlModel
from harmon.execute.physics.report import RunFacts, physics_report
from harmon.execute.physics.simulation import PhysicsSimulation
from harmon.execute.plan import ExecutionPlan
from harmon.geometry import wxyz_to_xyzw, xyzw_to_wxyz
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class PhysicsResult:
    report: dict  # ``report.json`` -> ``sim``
    motion: RobotMotion  # the simulated motion at the control rate
    video: Path | None = None

    @property
    def outcome(self) -> str:
        return self.report["outcome"]


def simulate_physics(
    plan: ExecutionPlan,
    robot: RobotModel,
    *,
    config: PhysicsConfig | None = None,
    control: ControlModel | None = None,
) -> PhysicsResult:
    """Run ``plan`` on ``robot`` in MuJoCo with a free base under the whole-body controller."""
    config = config or PhysicsConfig()
    sim = PhysicsSimulation(plan, robot, config, control)
    recording, fall, wall, cpu = sim.run()
    arrays = recording.arrays()
    facts = RunFacts(
        fall=fall,
        wall_s=wall,
        cpu_s=cpu,
        steps=sum(w.steps for w in sim.walk_plans),
        walks=len(sim.walk_plans),
        kept_standing=sim.kept_standing,
        unplanned=sim.unplanned,
        liftoff_delays=tuple(sim.gate.liftoff_delays),
        refused=tuple((t, load.as_dict()) for t, load in sim.gate.refused),
        flight_share=sim.ref.flight_share,
        fallbacks=sim.controller.fallbacks,
        controlled=sim.control.joints,
    )
    report = physics_report(arrays, recording.torque_ratio, facts, plan, robot, config)
    report["supports"] = {side: s.as_dict() for side, s in sim.control.supports.items()}
    log.info("physics: %s (%.1fx real time)", report["outcome"], report["real_time_factor"] or 0.0)
    motion = simulated_motion(robot, arrays, plan.rate)
    return PhysicsResult(report, motion)


def simulated_motion(robot: RobotModel, arrays: dict[str, np.ndarray], rate: float) -> RobotMotion:
    """The recorded trajectory as a motion: joints inside the URDF limits, mimic joints by their rule."""
    joints = robot.clip(arrays["joints"])
    root = arrays["root"]
    return robot.make_motion(
        rate, joints, root[:, :3], root[:, 3:] / np.linalg.norm(root[:, 3:], axis=1, keepdims=True), source="simulation"
    )


def resample(motion: RobotMotion, fps: float) -> RobotMotion:
    """``motion`` at ``fps`` [Hz] over the same duration (joints and position linear, rotation slerp)."""
    if abs(fps - motion.fps) < 1e-9 or motion.num_frames < 2:
        return motion
    src = np.arange(motion.num_frames) / motion.fps
    times = np.arange(int(np.floor(motion.duration * fps + 1e-9)) + 1) / fps
    joints = np.column_stack([np.interp(times, src, motion.joint_pos[:, j]) for j in range(motion.joint_pos.shape[1])])
    pos = np.column_stack([np.interp(times, src, motion.root_pos[:, i]) for i in range(3)])
    rot = Slerp(src, Rotation.from_quat(wxyz_to_xyzw(motion.root_quat)))(np.clip(times, 0.0, src[-1]))
    return RobotMotion(
        motion.robot, fps, motion.joint_names, joints, pos, xyzw_to_wxyz(rot.as_quat()), motion.text, motion.source
    )
