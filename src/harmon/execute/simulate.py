"""Kinematic playback in MuJoCo (``--sim-base welded``): the exported targets played on the
simulated robot with its root link held on the planned path. The default, ``--sim-base free``,
puts the robot on its own feet instead (:mod:`harmon.execute.physics`).

The model is :func:`harmon.robots.mujoco_model.build_mjspec` with, added here:

- a mocap body welded to the root link (the spec's ``root_frame``): the base is driven along the
  planned root trajectory by a stiff weld constraint (the walking controller's job on the real robot);
- a PD position actuator on every actuated joint (mimic joints follow through the model's joint
  equality constraints), force-limited to the URDF efforts, plus rotor armature so that the light
  finger links stay stable at the time step. Stiffness and armature come from the robot spec's
  ``[execution]`` settings (the joint's own, else its group's), else the generic per-group values
  below; :class:`SimConfig` may override a group;
- the control targets are the exported joint targets, linearly interpolated between control ticks
  (as joint drivers do between 50 Hz set points).

Reported: tracking error per joint group (RMS and worst, degrees, measured at the control ticks),
contacts (robot-robot and robot-floor, by body pair with time ranges), and a video of the
simulated motion through :func:`harmon.render.render_motion`.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from harmon.errors import UnknownNameError
from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.plan import ExecutionPlan
from harmon.robots.model import RobotModel
from harmon.robots.spec import HAND_GROUPS, UPPER_BODY_GROUPS
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

TARGET_BODY = "harmon_root_target"

# Generic per-group values for a spec that gives none (a ~1.5 m electric humanoid):
# kp [N m/rad]; kd from a damping ratio on the joint's own inertia (+ armature)
GENERIC_KP = {
    "legs": 600.0,
    "waist": 600.0,
    "head": 60.0,
    "left_arm": 300.0,
    "right_arm": 300.0,
    "left_hand": 3.0,
    "right_hand": 3.0,
}
# rotor inertia reflected through the gearbox [kg m^2]
GENERIC_ARMATURE = {
    "legs": 0.1,
    "waist": 0.1,
    "head": 0.005,
    "left_arm": 0.02,
    "right_arm": 0.02,
    "left_hand": 0.0005,
    "right_hand": 0.0005,
}
REPORT_GROUPS = (*UPPER_BODY_GROUPS, *HAND_GROUPS, "legs")


SIM_BASES = ("free", "welded")


@dataclass(frozen=True)
class SimConfig:
    base: str = "free"
    """``free``: the robot stands on its own feet under the whole-body controller
    (:mod:`harmon.execute.physics`); ``welded``: kinematic playback, the root link welded to the
    planned path and the joints PD-tracked (this module)."""

    physics: PhysicsConfig = field(default_factory=PhysicsConfig)
    """Options of the free-base simulation."""

    timestep: float = 0.002  # [s]
    kp: dict[str, float] = field(default_factory=dict)  # group -> [N m/rad], overriding the spec
    damping_ratio: float = 1.0  # [-] kd = 2 * ratio * sqrt(kp * (inertia + armature))
    armature: dict[str, float] = field(default_factory=dict)  # group -> [kg m^2], overriding the spec
    weld_solref: tuple[float, float] = (0.01, 1.0)  # MuJoCo solref of the base weld
    video_fps: float = 30.0  # [Hz]
    video_size: int = 480  # [px]

    def __post_init__(self) -> None:
        if self.base not in SIM_BASES:
            raise UnknownNameError("simulation base", self.base, SIM_BASES)

    def value(self, robot: RobotModel, joint: str, group: str, key: str) -> float:
        """kp or armature of ``joint`` (in ``group``): this config, the spec, the generic table."""
        override = (self.kp if key == "kp" else self.armature).get(group)
        if override is not None:
            return override
        spec_value = robot.spec.execution.setting(joint, group, key)
        if spec_value is not None:
            return spec_value
        return (GENERIC_KP if key == "kp" else GENERIC_ARMATURE)[group]


@dataclass(frozen=True)
class SimResult:
    tracking_rms_deg: dict[str, float]  # group -> RMS over ticks and joints
    tracking_max_deg: dict[str, float]  # group -> worst error
    joint_rms_deg: dict[str, float]  # joint -> RMS
    contacts: list[dict]
    base_error_cm: float  # worst gap between the simulated and the planned pelvis
    motion: RobotMotion  # the simulated motion at the control rate
    video: Path | None = None
    seconds: float = 0.0

    def summary(self) -> dict:
        return {
            "tracking_rms_deg": self.tracking_rms_deg,
            "tracking_max_deg": self.tracking_max_deg,
            "base_error_cm": round(self.base_error_cm, 3),
            "contacts": self.contacts,
            "video": self.video.name if self.video else None,
            "seconds": round(self.seconds, 3),
        }


def _group_of(robot: RobotModel) -> dict[str, str]:
    return {j: g for g, joints in robot.spec.groups.items() for j in joints}


def build_sim_model(robot: RobotModel, config: SimConfig):
    """Compiled MuJoCo model with the base weld and the PD actuators; also actuator joint names."""
    import mujoco

    from harmon.robots.mujoco_model import build_mjspec

    spec = build_mjspec(robot, colored=True)
    spec.option.timestep = config.timestep
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    target = spec.worldbody.add_body(name=TARGET_BODY, mocap=True)
    weld = spec.add_equality(type=mujoco.mjtEq.mjEQ_WELD, objtype=mujoco.mjtObj.mjOBJ_BODY)
    weld.name1, weld.name2 = robot.spec.root_frame, target.name
    weld.solref = list(config.weld_solref)
    group_of = _group_of(robot)
    effort = dict(zip(robot.joint_names, _efforts(robot), strict=True))
    actuated = [n for n in robot.actuated_names if n in group_of]
    for name in robot.joint_names:
        group = group_of.get(name, _mimic_group(robot, name, group_of))
        spec.joint(name).armature = config.value(robot, name, group, "armature")
    for name in actuated:
        act = spec.add_actuator(name=f"pd_{name}", target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_position(kp=config.value(robot, name, group_of[name], "kp"), dampratio=config.damping_ratio)
        if effort[name] > 0:
            act.forcelimited = True
            act.forcerange = [-effort[name], effort[name]]
    # the fingers of one hand touch each other and the palm by design
    for hand in HAND_GROUPS:
        bodies = [b.name for b in spec.bodies if robot.parts.get(b.name) == hand]
        for i, a in enumerate(bodies):
            for b in bodies[i + 1 :]:
                spec.add_exclude(bodyname1=a, bodyname2=b)
    for a, b in robot.spec.collisions.ignore:  # pairs the spec says touch by design
        spec.add_exclude(bodyname1=a, bodyname2=b)
    return spec.compile(), tuple(actuated)


def _efforts(robot: RobotModel) -> np.ndarray:
    idx = np.array([robot.model.joints[robot.model.getJointId(n)].idx_v for n in robot.joint_names])
    return robot.model.effortLimit[idx].copy()


def _mimic_group(robot: RobotModel, joint: str, group_of: dict[str, str]) -> str:
    for rule in robot.mimic:
        if rule.joint == joint:
            return group_of.get(rule.source, "legs")
    return "legs"


def simulate_plan(
    plan: ExecutionPlan,
    robot: RobotModel,
    *,
    out_dir: Path | None = None,
    config: SimConfig = SimConfig(),
    video: bool = True,
) -> SimResult:
    """Play ``plan`` in MuJoCo; with ``out_dir`` and ``video``, render the result into ``out_dir``."""
    import time

    import mujoco

    from harmon.execute.contacts import ContactLog
    from harmon.robots.mujoco_model import joint_qpos_addresses, root_qpos_address

    start = time.perf_counter()
    model, actuated = build_sim_model(robot, config)
    data = mujoco.MjData(model)
    root = root_qpos_address(model)
    qadr = joint_qpos_addresses(model, robot.joint_names)
    act_cols = np.array([robot.joint_names.index(n) for n in actuated])
    targets = plan.joints.targets  # (N, J)
    n, rate = len(targets), plan.rate
    data.qpos[root : root + 3], data.qpos[root + 3 : root + 7] = plan.root_pos[0], plan.root_quat[0]
    data.qpos[qadr] = targets[0]
    data.mocap_pos[0], data.mocap_quat[0] = plan.root_pos[0], plan.root_quat[0]
    data.ctrl[:] = targets[0, act_cols]
    mujoco.mj_forward(model, data)
    substeps = max(int(round(1.0 / (rate * model.opt.timestep))), 1)
    sim_qpos = np.empty((n, len(robot.joint_names)))
    sim_root = np.empty((n, 7))
    contacts = ContactLog(model, robot)
    for k in range(n):
        sim_qpos[k], sim_root[k] = data.qpos[qadr], data.qpos[root : root + 7]
        contacts.record(data, k / rate)
        if k == n - 1:
            break
        for s in range(substeps):
            a = (s + 1) / substeps
            data.ctrl[:] = (1 - a) * targets[k, act_cols] + a * targets[k + 1, act_cols]
            data.mocap_pos[0] = (1 - a) * plan.root_pos[k] + a * plan.root_pos[k + 1]
            data.mocap_quat[0] = _nlerp(plan.root_quat[k], plan.root_quat[k + 1], a)
            mujoco.mj_step(model, data)
    error = np.rad2deg(sim_qpos - targets)  # (N, J)
    rms, worst, per_joint = _tracking(robot, error)
    simulated = RobotMotion(
        plan.robot, rate, robot.joint_names, sim_qpos, sim_root[:, :3], sim_root[:, 3:], source="simulation"
    )
    base_err = float(np.max(np.linalg.norm(sim_root[:, :3] - plan.root_pos, axis=1)))
    video_path = None
    if video and out_dir is not None:
        from harmon.render import render_motion

        rendered = render_motion(simulated, out_dir, robot=robot, fps=config.video_fps, size=config.video_size)
        video_path = rendered.video
    return SimResult(
        rms, worst, per_joint, contacts.summary(), 100 * base_err, simulated, video_path, time.perf_counter() - start
    )


def _nlerp(q0: np.ndarray, q1: np.ndarray, a: float) -> np.ndarray:
    q1 = q1 if np.dot(q0, q1) >= 0 else -q1
    q = (1 - a) * q0 + a * q1
    return q / np.linalg.norm(q)


def _tracking(robot: RobotModel, error: np.ndarray) -> tuple[dict, dict, dict]:
    rms, worst = {}, {}
    for group in REPORT_GROUPS:
        cols = robot.group_indices(group)
        if len(cols) == 0:
            continue  # the robot has no such group (no head, no hands)
        rms[group] = round(float(np.sqrt(np.mean(error[:, cols] ** 2))), 3)
        worst[group] = round(float(np.max(np.abs(error[:, cols]))), 3)
    per_joint = {n: round(float(np.sqrt(np.mean(error[:, j] ** 2))), 3) for j, n in enumerate(robot.joint_names)}
    return rms, worst, per_joint
