"""The simulation loop: MuJoCo steps the robot, the whole-body controller drives it.

Standing segments of the plan follow the motion's own lower body
(:mod:`~harmon.execute.physics.standing`); walking segments follow the walking pattern generator
driven by the locomotion commands (:mod:`~harmon.execute.physics.walking`), except those where the
motion's own feet never step (a bow or a kick shifting the pelvis far enough to be planned as a walk:
:meth:`MotionReference.steps_during`), which stay standing segments; the waist, head and
arms follow the upper-body targets throughout, linearly interpolated between control ticks, the
fingers their servo targets. A walk starts from where the robot stands when its segment begins;
a standing segment is anchored on where the feet are when it begins. Every physics step runs one
QP; every control tick is recorded and checked for a fall.
"""

from __future__ import annotations

import itertools
import logging
import time
from dataclasses import replace

import mujoco
import numpy as np
from scipy.ndimage import gaussian_filter1d

from harmon.execute.locomotion import Segment, integrate_commands
from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.physics.control_model import FOOT_FRAMES, SOLE_FRAMES, ControlModel, build_control_model
from harmon.execute.physics.controller import FootTarget, Targets, WholeBodyController
from harmon.execute.physics.falls import Fall, FallDetector
from harmon.execute.physics.footsteps import plan_footsteps
from harmon.execute.physics.gates import ContactGate
from harmon.execute.physics.motion_reference import SIDES, motion_reference
from harmon.execute.physics.recording import Recording
from harmon.execute.physics.scene import build_scene
from harmon.execute.physics.single_support import Load, one_foot_stance
from harmon.execute.physics.standing import StandingPlan, anchor_between, planar
from harmon.execute.physics.walking import WalkPlan
from harmon.execute.plan import ExecutionPlan
from harmon.geometry import quat_heading, yaw_quat
from harmon.robots.model import RobotModel
from harmon.robots.soles import lowest_point
from harmon.types import RobotMotion

log = logging.getLogger(__name__)


def _pieces(segment: Segment, longest: float) -> list[Segment]:
    """``segment`` cut into walks of at most ``longest`` [s] of commands (each planned on its own:
    placo's pattern generator solves one QP over a whole walk, and a long one is slow to solve)."""
    count = max(int(np.ceil((segment.end - segment.start) / longest - 1e-9)), 1)
    edges = np.linspace(segment.start, segment.end, count + 1)
    return [Segment("walk", float(a), float(b)) for a, b in itertools.pairwise(edges)]


def flat(frame: np.ndarray) -> np.ndarray:
    """(4, 4) ``frame`` with its heading kept and its roll and pitch removed."""
    out = frame.copy()
    heading = np.arctan2(frame[1, 0], frame[0, 0])
    c, s = np.cos(heading), np.sin(heading)
    out[:3, :3] = ((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0))
    return out


START_FLAT_DEG = 10.0  # [deg] a foot of the first pose tilted more does not stand (see _start_pose)
DESCEND_M = 0.01  # [m] a landing foot that has not touched yet is aimed this far below the floor
DESCEND_SPEED = 0.1  # [m/s]
SPACING_GAP = 0.04  # [m] least gap between the soles of a walk (see PhysicsSimulation._walk_spacing)


class PhysicsSimulation:
    """One run of ``plan`` on ``robot`` (module docstring); :meth:`run` plays it."""

    def __init__(
        self, plan: ExecutionPlan, robot: RobotModel, config: PhysicsConfig, control: ControlModel | None = None
    ) -> None:
        self.plan, self.robot, self.config = plan, robot, config
        self.control = control or build_control_model(robot)
        self.scene = build_scene(robot, self.control, config)
        self.data = mujoco.MjData(self.scene.model)
        self.ref = motion_reference(robot, self.control, plan.whole_body_motion(), config)
        self.controller = WholeBodyController(self.control, robot.spec.execution.whole_body, config)
        self.gate = ContactGate(self.control, config)
        self.rate, self.ticks = plan.rate, len(plan.joints.targets)
        self.end_time = (self.ticks - 1) / self.rate
        legs = {j for leg in self.control.legs for j in leg.joints}
        self.upper = tuple(j for j in self.control.joints if j not in legs)
        self._upper_cols = robot.indices(self.upper)
        walks = [s for s in plan.locomotion.segments if s.mode == "walk"]
        stepping = [s for s in walks if self.ref.steps_during(s.start, s.end)]
        self.walks: list[Segment] = [piece for s in stepping for piece in _pieces(s, config.walk_piece_s)]
        self.kept_standing = len(walks) - len(self.walks)  # walk segments whose motion never steps
        self.unplanned = 0  # walks placo could not plan, stood through
        self.walk: WalkPlan | None = None
        self.stand: StandingPlan | None = None
        self.walk_plans: list[WalkPlan] = []
        self._walk_posture: dict[str, float] = {}
        self._stance_loads: dict[str, Load] = {}
        self._sole_in_foot = {side: self.control.sole_in_foot(side) for side in SIDES}
        self._root_body = mujoco.mj_name2id(self.scene.model, mujoco.mjtObj.mjOBJ_BODY, robot.spec.root_frame)
        self._place_start()
        bodies = tuple(
            mujoco.mj_name2id(self.scene.model, mujoco.mjtObj.mjOBJ_BODY, leg.foot) for leg in self.control.legs
        )
        self.recording = Recording(self.scene, (bodies[0], bodies[1]))
        torso = robot.spec.keypoints["torso"]
        _, rotations = robot.motion_frames(plan.whole_body_motion(), [torso])
        tilt = np.arccos(np.clip(rotations[:, 0, 2, 2], -1.0, 1.0))  # (N,) [rad] the motion's own
        height = float(self.data.qpos[self.scene.root_qadr + 2])
        self.falls = FallDetector(self.scene, torso, height, tilt, self.rate, config)

    def _place_start(self) -> None:
        """The robot at :meth:`_start_pose`, its lowest sole on the floor, at rest."""
        scene, data = self.scene, self.data
        first = self._start_pose()
        pos, rot = self.robot.motion_frames(first, [leg.foot for leg in self.control.legs])
        lowest = min(
            float(lowest_point(self.robot, leg.foot, pos[:1, i], rot[:1, i])[0])
            for i, leg in enumerate(self.control.legs)
        )
        r = scene.root_qadr
        data.qpos[r : r + 3] = first.root_pos[0] - np.array([0.0, 0.0, lowest])
        data.qpos[r + 3 : r + 7] = first.root_quat[0]
        data.qpos[scene.joint_qadr] = first.joint_pos[0]
        data.qvel[:] = 0.0
        mujoco.mj_forward(scene.model, data)

    def _start_pose(self) -> RobotMotion:
        """The plan's first pose as a one-frame motion; where a foot of it is not flat (a clip cut
        mid-stride, a heel already up), the legs bent as for walking under a level root instead:
        the robot starts standing on both feet."""
        plan = self.plan
        first = plan.whole_body_motion()
        first = replace(
            first, joint_pos=first.joint_pos[:1].copy(), root_pos=first.root_pos[:1], root_quat=first.root_quat[:1]
        )
        _, rot = self.robot.motion_frames(first, [leg.foot for leg in self.control.legs])
        tilt = np.degrees(np.arccos(np.clip(rot[0, :, 2, 2], -1.0, 1.0)))  # (2,) [deg]
        if tilt.max() <= START_FLAT_DEG:
            return first
        log.info("the plan starts with a foot tilted %.0f deg; the robot starts on both feet", tilt.max())
        legs = self.control.walk_posture
        joints = first.joint_pos.copy()
        joints[0, self.robot.indices(tuple(legs))] = list(legs.values())
        return replace(first, joint_pos=joints, root_quat=yaw_quat(float(quat_heading(first.root_quat[0])))[None])

    def run(self) -> tuple[Recording, Fall | None, float, float]:
        """Play the plan: (recording, the fall if any, wall-clock seconds, CPU seconds of this process)."""
        substeps = max(int(round(1.0 / (self.rate * self.config.timestep))), 1)
        wall, cpu, fall, k = time.perf_counter(), time.process_time(), None, 0
        while True:
            t = k / self.rate
            self._supervise(t)
            q, qd = self.scene.placo_state(self.data)
            self._record(t, q, qd)
            fall = fall or self.falls.check(self.data, t)
            if self._done(t, fall):
                break
            for s in range(substeps):
                self._step(t + s * self.config.timestep)
            k += 1
        return self.recording, fall, time.perf_counter() - wall, time.process_time() - cpu

    def _done(self, t: float, fall: Fall | None) -> bool:
        if fall is not None:
            return t >= fall.time + self.config.after_fall_s
        walking = self.walk is not None and t < self.walk.end
        return (t >= self.end_time and not walking) or t >= self.end_time + self.config.finish_s

    def _supervise(self, t: float) -> None:
        """Start and end walks and standing segments at ``t``."""
        placo = self.control.placo
        placo.state.q, placo.state.qd = self.scene.placo_state(self.data)
        placo.update_kinematics()
        if self.walk is not None and t >= self.walk.end:
            self.walk = None
        if self.walk is None and self.walks and t >= self.walks[0].start - 1e-9:
            self._start_walk(t, self.walks.pop(0))
        elif self.walk is None and self.stand is None:
            self._start_stand(t)
        elif self.stand is not None and self.stand.due(t):
            self.stand.replan(t, np.asarray(placo.com_world()), np.asarray(placo.com_jacobian()) @ placo.state.qd)

    def _start_walk(self, t: float, segment: Segment) -> None:
        placo = self.control.placo
        root = self.scene.root_pose(self.data)
        pelvis = np.array([root[0], root[1], float(quat_heading(root[3:]))])
        first, last = (int(round(x * self.rate)) for x in (segment.start, segment.end))
        poses = integrate_commands(self.plan.locomotion.commands[first : last + 1], self.rate, pelvis)
        duration = (len(poses) - 1) / self.rate
        period = self.control.walking.single_support_s + self.control.walking.double_support_s
        if len(poses) > 2:  # the commands still sway with the human gait; steps follow the path, not the sway
            poses = gaussian_filter1d(poses, period * self.rate, axis=0, mode="nearest")

        def path(tau: float) -> np.ndarray:
            x = float(np.clip(tau * self.rate, 0, len(poses) - 1))
            i = min(int(x), len(poses) - 2) if len(poses) > 1 else 0
            a = x - i
            return poses[i] if len(poses) == 1 else (1 - a) * poses[i] + a * poses[i + 1]

        feet = {side: planar(np.asarray(placo.get_T_world_frame(FOOT_FRAMES[side]))) for side in SIDES}
        limits = self.control.walking
        spacing = limits.feet_spacing or self._walk_spacing(feet, float(pelvis[2]))
        steps = plan_footsteps(path, duration, feet, pelvis, limits, spacing, self.config.max_extra_steps)
        try:
            self.walk = WalkPlan(self.control, limits, steps, t, np.asarray(placo.com_world()))
        except RuntimeError as error:  # placo found no pendulum even with soft supports: stand instead
            log.warning("walk at %.2f s could not be planned (%s); the robot stands through it", t, error)
            self.unplanned += 1
            self._start_stand(t)
            return
        self.walk_plans.append(self.walk)
        self._walk_posture = dict(self.control.walk_posture)
        self.stand = None
        log.debug("walk at %.2f s: %d steps until %.2f s", t, self.walk.steps, self.walk.end)

    def _walk_spacing(self, feet: dict[str, np.ndarray], heading: float) -> float:
        """[m] feet spacing of a walk whose spec sets none: the feet as the robot stands when the walk
        starts, across its ``heading`` [rad], no wider than with every joint at zero and no narrower
        than a sole's width plus ``SPACING_GAP`` (a walk does not splay the legs first, nor cross them)."""
        left = np.array([-np.sin(heading), np.cos(heading)])
        standing = abs(float((feet["left"][:2] - feet["right"][:2]) @ left))
        narrowest = max(s.sole.width for s in self.control.supports.values()) + SPACING_GAP
        return float(np.clip(standing, narrowest, max(self.control.stance_width, narrowest)))

    def _start_stand(self, t: float) -> None:
        tick = min(int(round(t * self.rate)), self.ticks - 1)
        last = self.ticks - 1
        if self.walks:
            last = max(tick, min(last, int(round(self.walks[0].start * self.rate)) - 1))
        placo = self.control.placo
        sim_feet = {side: np.asarray(placo.get_T_world_frame(FOOT_FRAMES[side])) for side in SIDES}
        motion_feet = {side: self.ref.feet[tick, i] for i, side in enumerate(SIDES)}
        down = {side: bool(self.gate.standing[side]) for side in SIDES}
        anchor = anchor_between(motion_feet, sim_feet, down)
        com = np.asarray(placo.com_world())
        com_velocity = np.asarray(placo.com_jacobian()) @ placo.state.qd
        self.stand = StandingPlan(self.ref, self.control, anchor, tick, max(last, tick), self.config, com, com_velocity)
        for lifted, start in self.stand.lift_phases():  # a lift the motors cannot hold is not tried
            load = self._stance_load("right" if lifted == "left" else "left")
            if load.ratio > 1.0:
                self.stand.hold(lifted, start, com, com_velocity)
                self.gate.refused.append((start, load))

    def _stance_load(self, side: str) -> Load:
        """What standing on foot ``side`` takes (from the posture at the first standing segment)."""
        if side not in self._stance_loads:
            self._stance_loads[side] = one_foot_stance(self.control, side)
        return self._stance_loads[side]

    def _upper_targets(self, t: float) -> tuple[dict[str, tuple[float, float]], np.ndarray]:
        """Waist, head and arm (position, velocity) targets, and the finger servo targets, at ``t``."""
        targets = self.plan.joints.targets
        x = float(np.clip(t * self.rate, 0.0, self.ticks - 1))
        i = min(int(x), self.ticks - 2) if self.ticks > 1 else 0
        j, a = min(i + 1, self.ticks - 1), x - i
        now = (1 - a) * targets[i] + a * targets[j]
        speed = (targets[j] - targets[i]) * self.rate if x < self.ticks - 1 else np.zeros_like(now)
        upper = {n: (float(now[c]), float(speed[c])) for n, c in zip(self.upper, self._upper_cols, strict=True)}
        return upper, now[self.scene.servo_cols]

    def _step(self, t: float) -> None:
        q, qd = self.scene.placo_state(self.data)
        targets, servo = self._targets(t, q, qd)
        tau = self.controller.torques(q, qd, targets)
        self.recording.torques(tau, self.control.efforts)
        self.data.ctrl[: len(tau)] = tau
        self.data.ctrl[len(tau) :] = servo
        self.data.xfrc_applied[self._root_body, :3] = sum(
            (np.asarray(p.force, dtype=float) for p in self.config.pushes if p.active(t)), np.zeros(3)
        )
        mujoco.mj_step(self.scene.model, self.data)

    def _targets(self, t: float, q: np.ndarray, qd: np.ndarray) -> tuple[Targets, np.ndarray]:
        placo = self.control.placo
        placo.state.q, placo.state.qd = q, qd
        placo.update_kinematics()
        upper, servo = self._upper_targets(t)
        sample = self.walk.sample(t) if self.walk is not None else self.stand.sample(t)  # type: ignore[union-attr]
        com = np.asarray(placo.com_world())
        feet = {}
        for side in SIDES:
            other = "right" if side == "left" else "left"
            actual = np.asarray(placo.get_T_world_frame(FOOT_FRAMES[side]))
            wait_for = None if self.walk is not None else np.asarray(placo.get_T_world_frame(FOOT_FRAMES[other]))
            refusals = len(self.gate.refused)
            standing, descending = self.gate.decide(side, sample.standing[side], t, actual[2, 3], com, wait_for)
            if len(self.gate.refused) > refusals and self.stand is not None:  # that foot stays down
                self.stand.hold(side, t, com, np.asarray(placo.com_jacobian()) @ placo.state.qd)
            pose = sample.feet[side] @ self._sole_in_foot[side]
            velocity = np.asarray(sample.feet_velocity[side], dtype=float)
            if descending:
                pose = pose.copy()
                pose[2, 3] = min(pose[2, 3], actual[2, 3]) - DESCEND_M
                velocity = np.array([0.0, 0.0, -DESCEND_SPEED])
            if standing:  # where it is, flat on the floor
                pose = flat(np.asarray(placo.get_T_world_frame(SOLE_FRAMES[side])))
            feet[side] = FootTarget(pose, velocity, standing)
        walking = self.walk is not None
        gains = self.robot.spec.execution.whole_body
        targets = Targets(
            com=sample.com,
            com_velocity=sample.com_velocity,
            com_acceleration=sample.com_acceleration,
            trunk=sample.trunk,
            feet=feet,
            joints=upper,
            posture=self._walk_posture if walking else sample.posture,  # type: ignore[union-attr]
            posture_weight=gains.posture_weight if walking else gains.posture_weight_standing,
            walking=walking,
        )
        return targets, servo

    def _record(self, t: float, q: np.ndarray, qd: np.ndarray) -> None:
        placo = self.control.placo
        placo.state.q, placo.state.qd = q, qd
        placo.update_kinematics()
        if self.walk is None and self.stand is not None:
            sample = self.stand.sample(t)
            wanted, legs = sample.com_wanted, np.array([sample.posture[j] for j in self.ref.leg_joints])
        else:
            wanted, legs = np.full(3, np.nan), np.full(len(self.ref.leg_joints), np.nan)
        self.recording.tick(self.data, t, np.asarray(placo.com_world()), self.walk is not None, wanted, legs)
