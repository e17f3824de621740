"""From a robot motion to what the robot is sent: one clock, walking commands, safe joint targets."""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from harmon.execute.avoidance import AvoidanceConfig, avoid_self_collisions
from harmon.execute.locomotion import LocomotionConfig, LocomotionPlan, plan_locomotion, required_slowdown
from harmon.execute.safety import (
    EnvelopeConfig,
    JointLimits,
    Violation,
    actuated_limits,
    check_envelope,
    limit_trajectory,
    robot_limits,
)
from harmon.execute.timeline import Timeline, build_timeline
from harmon.execute.upper_body import JointTargets, expand_mimic, joint_slowdown, resample_joints, upper_body_joints
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

CHANGED_TOL = 1e-6  # [rad] a limiter change smaller than this is not a repair


@dataclass(frozen=True)
class PlanConfig:
    rate: float = 50.0  # [Hz] control rate
    max_slowdown: float = 4.0  # [-] most the clock may slow for walking; joints have their own cap
    locomotion: LocomotionConfig = field(default_factory=LocomotionConfig)
    envelope: EnvelopeConfig = field(default_factory=EnvelopeConfig)
    avoidance: AvoidanceConfig = field(default_factory=AvoidanceConfig)


@dataclass(frozen=True)
class ExecutionPlan:
    robot: str
    timeline: Timeline
    locomotion: LocomotionPlan
    joints: JointTargets  # every movable joint (mimic included), inside the envelope
    upper_body: JointTargets  # waist, head, arms, hands: what position control receives
    root_pos: np.ndarray  # (N, 3) [m] planned pelvis position at each tick
    root_quat: np.ndarray  # (N, 4) wxyz planned pelvis orientation at each tick
    input_violations: tuple[Violation, ...]  # limits the source motion broke (at its own fps)
    repairs: tuple[dict, ...]  # joints the limiter had to change, with how much
    exported_violations: tuple[Violation, ...]  # limits the exported targets break: empty
    limits: JointLimits  # the limits every joint was held to
    avoidance: dict = field(default_factory=dict)  # what the self-collision avoidance changed

    @property
    def rate(self) -> float:
        return self.timeline.rate

    def whole_body_motion(self, text: str = "", source: str = "") -> RobotMotion:
        """The executed motion at the control rate (planned root, enveloped joints)."""
        return RobotMotion(
            robot=self.robot,
            fps=self.rate,
            joint_names=self.joints.joint_names,
            joint_pos=self.joints.targets,
            root_pos=self.root_pos,
            root_quat=self.root_quat,
            text=text,
            source=source,
        )

    def safety_report(self) -> dict:
        return {
            "input_violations": [v.as_dict() for v in self.input_violations],
            "time_scaling": {**self.timeline.summary(), "stretched": self.timeline.stretched},
            "repairs": list(self.repairs),
            "exported_violations": [v.as_dict() for v in self.exported_violations],
            "collision_avoidance": self.avoidance,
        }


def _root_at(motion: RobotMotion, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    src = np.arange(motion.num_frames) / motion.fps
    pos = np.column_stack([np.interp(times, src, motion.root_pos[:, i]) for i in range(3)])
    xyzw = np.concatenate([motion.root_quat[:, 1:], motion.root_quat[:, :1]], axis=1)
    if motion.num_frames < 2:
        rot = Rotation.from_quat(np.repeat(xyzw[:1], len(times), axis=0))
    else:
        rot = Slerp(src, Rotation.from_quat(xyzw))(np.clip(times, 0.0, src[-1]))
    q = rot.as_quat()
    return pos, np.concatenate([q[:, 3:], q[:, :3]], axis=1)


def _resample(values: np.ndarray, n: int) -> np.ndarray:
    if len(values) == n:
        return values
    return np.interp(np.linspace(0, 1, n), np.linspace(0, 1, len(values)), values)


def plan_execution(motion: RobotMotion, robot: RobotModel, config: PlanConfig = PlanConfig()) -> ExecutionPlan:
    """Everything ``robot`` will be sent for ``motion``, inside the safety envelope."""
    limits = robot_limits(robot, config.envelope)
    act = actuated_limits(robot, limits)
    source = robot.reorder(motion)  # (T, J) in the robot's order; raises on a missing joint
    input_violations = tuple(check_envelope(source, motion.fps, limits))

    m = max(int(np.ceil(motion.duration * config.rate)) + 1, 2)
    walk_need = np.minimum(_resample(required_slowdown(motion, config.locomotion), m), config.max_slowdown)
    joint_need = _resample(joint_slowdown(motion, robot, act, config.rate, config.envelope), m)
    timeline = build_timeline(
        motion.duration, config.rate, np.maximum(walk_need, joint_need), max_scale=config.max_slowdown
    )

    locomotion = plan_locomotion(motion, timeline, config.locomotion)
    root_pos, root_quat = _root_at(motion, timeline.motion_time)
    wanted = resample_joints(motion, robot, act, timeline.motion_time)  # (N, A)
    safe = limit_trajectory(wanted, config.rate, act)
    avoidance = {"enabled": False}
    if config.avoidance.enabled:
        # on the enveloped pose (the legs too may have been clamped), then enveloped again
        full, avoidance = avoid_self_collisions(
            robot,
            root_pos,
            root_quat,
            expand_mimic(robot, safe, act.names),
            config.rate,
            config.avoidance,
        )
        if avoidance["ticks_adjusted"]:
            avoided = full[:, robot.indices(act.names)]
            wanted = np.where(avoided != safe, avoided, wanted)  # abduction is not a limiter repair
            safe = limit_trajectory(avoided, config.rate, act)
    repairs = _repairs(act.names, wanted, safe)
    full = expand_mimic(robot, safe, act.names)
    joints = JointTargets(config.rate, robot.joint_names, full)
    exported = tuple(check_envelope(full, config.rate, limits))
    if exported:
        log.error("exported targets break %d limits: %s", len(exported), exported[:3])
    if input_violations:
        log.info("source motion breaks %d joint limits; repaired", len(input_violations))
    return ExecutionPlan(
        robot=robot.spec.name,
        timeline=timeline,
        locomotion=locomotion,
        joints=joints,
        upper_body=joints.select(upper_body_joints(robot)),
        root_pos=root_pos,
        root_quat=root_quat,
        input_violations=input_violations,
        repairs=repairs,
        exported_violations=exported,
        limits=limits,
        avoidance=avoidance,
    )


def _repairs(names: tuple[str, ...], wanted: np.ndarray, safe: np.ndarray) -> tuple[dict, ...]:
    change = np.abs(safe - wanted)
    out = []
    for j in np.flatnonzero(change.max(axis=0, initial=0.0) > CHANGED_TOL):
        out.append(
            {
                "joint": names[j],
                "repair": "clamped",
                "ticks_changed": int(np.count_nonzero(change[:, j] > CHANGED_TOL)),
                "max_change_deg": round(float(np.rad2deg(change[:, j].max())), 4),
            }
        )
    return tuple(out)
