"""Per-frame inverse kinematics in the shape of pink, warm-started from the previous frame.

The finger joints, and any joint in no body group, are locked (the hands are the editing stage's
business), so the QP has the floating base plus the body joints (32 on the GR1). Each step
minimises a list of tasks (``tasks/``: the frame tasks, a posture task, a damping task) under a list
of limits (``limits/``: joint positions, a per-frame velocity budget, the floor), iterated
generically (``step``), with all frame Jacobians from one kinematics pass (``FrameKinematics``).
A new limit is one more entry in ``Retargeter.limits``.

Three ways to use it, one sweep each: ``solve`` (every frame), ``resolve`` (only the frames whose
targets changed, each run continued until it rejoins an earlier solution) and ``solve_upper_body``
(the floating base and the legs follow a given trajectory exactly).
"""

from __future__ import annotations

import logging
from collections.abc import Callable

import numpy as np
import pinocchio as pin

from harmon.retarget.collision_shapes import CollisionShapes, placing_frames
from harmon.retarget.config import IkConfig
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits import (
    ConfigurationLimit,
    FloorLimit,
    FrameAccelerationLimit,
    FrameVelocityLimit,
    Limit,
    SelfCollisionLimit,
)
from harmon.retarget.solution import IkFailure, IkSolution, Output
from harmon.retarget.step import Body, HeldBody
from harmon.retarget.sweep import FrameSolver
from harmon.retarget.targets import IkTargets
from harmon.retarget.tasks import DampingTask, FrameTasks, PostureTask, SeparationTask, Task
from harmon.retarget.tasks.posture import TrajectoryPostureTask
from harmon.robots.model import RobotModel
from harmon.robots.self_collision import self_collision_model

log = logging.getLogger(__name__)

Progress = Callable[[int, int], None]  # (frames done, frames in all)


class Retargeter:
    """IK over a robot model with the fingers locked."""

    def __init__(
        self, robot: RobotModel, config: IkConfig | None = None, locked_pose: np.ndarray | None = None
    ) -> None:
        """``locked_pose`` (nq of the full model): where the locked joints are held (the neutral pose
        by default); the fingers of a hand the editing stage curled, for the self-collision limit."""
        self.robot = robot
        self.config = config or IkConfig()
        full = robot.model
        # fingers (the editing stage's business), mimic joints and joints in no body group are locked
        body = set(robot.spec.body_joints)
        locked = [full.getJointId(n) for n in robot.joint_names if n in robot.mimic_joints or n not in body]
        self.locked_pose = pin.neutral(full) if locked_pose is None else np.array(locked_pose, dtype=float)
        self.model: pin.Model = pin.buildReducedModel(full, locked, self.locked_pose)
        self.joint_names = tuple(self.model.names[i] for i in range(2, self.model.njoints))
        names = self.config.task_names
        self.frames = {n: robot.spec.retarget_frames[n] for n in names}
        frame_list = list(dict.fromkeys([*self.frames.values(), *robot.spec.foot_frames]))
        shapes = self._collision_shapes(locked) if self.config.self_collision else None
        if shapes is not None:  # a frame on every collision shape's joint, for its bounding sphere
            frame_list = list(
                dict.fromkeys([*frame_list, *placing_frames(self.model, shapes.unique_joints, frame_list)])
            )
        self.kinematics = FrameKinematics(self.model, frame_list)
        neutral = robot.neutral_rotations([self.frames[n] for n in names])
        self.frame_tasks = FrameTasks(self.kinematics, self.frames, dict(zip(names, neutral, strict=True)), self.config)
        self.tasks: tuple[Task, ...] = (
            self.frame_tasks,
            PostureTask(self.model, self._posture_cost(), self._standing()),
            self._damping(),
        )
        self.catch_up_cost = np.r_[np.zeros(6), np.full(self.model.nv - 6, self.config.catch_up_cost)]
        self.limits = self._limits(shapes)
        # a pair held legs moved inside the safety distance is pulled out (``solve_upper_body``)
        self.held_tasks: tuple[Task, ...] = ()
        if shapes is not None:
            collision = self.limit("self-collision")
            assert isinstance(collision, SelfCollisionLimit)
            cfg = self.config
            self.held_tasks = (SeparationTask(collision, cfg.separation_distance, cfg.separation_cost),)
        held = [self.model.names[1], *robot.spec.groups["legs"]]  # the floating base is joint 1
        self._held_q = np.concatenate([self._q_span(j) for j in held])  # base and legs, configuration
        held_v = np.concatenate([self._v_span(j) for j in held])
        self._upper_v = np.setdiff1d(np.arange(self.model.nv), held_v)  # tangent coordinates of the upper body

    def _limits(self, shapes: CollisionShapes | None) -> tuple[Limit, ...]:
        """The limits every step iterates, in order: configuration, speed, floor, acceleration (when
        ``speed_change`` is set) and self-collision (when ``shapes`` are given)."""
        cfg, robot = self.config, self.robot
        limits: tuple[Limit, ...] = (
            ConfigurationLimit(self.model, cfg.configuration_gain),
            FrameVelocityLimit(self.model, cfg.speed_margin),
            FloorLimit(self.kinematics, robot, cfg.floor_gain),
        )
        if cfg.speed_change is not None:
            joints = {j for g in cfg.speed_change_groups for j in robot.spec.groups.get(g, ())}
            limits = (*limits, FrameAccelerationLimit(self.model, cfg.speed_change, joints))
        if shapes is not None:
            collision = SelfCollisionLimit(
                shapes,
                self.kinematics,
                cfg.collision_distance,
                cfg.collision_detection,
                cfg.collision_gain,
                cfg.collision_accuracy,
                cfg.collision_reuse,
            )
            limits = (*limits, collision)
        return limits

    # ---- set-up ------------------------------------------------------------------------------
    def _q_span(self, joint: str) -> np.ndarray:
        jm = self.model.joints[self.model.getJointId(joint)]
        return np.arange(jm.idx_q, jm.idx_q + jm.nq)

    def _v_span(self, joint: str) -> np.ndarray:
        jm = self.model.joints[self.model.getJointId(joint)]
        return np.arange(jm.idx_v, jm.idx_v + jm.nv)

    def _posture_cost(self) -> np.ndarray:
        cost = np.full(self.model.nv, self.config.posture_cost)
        cost[:6] = 0.0  # the floating base has no posture
        for side in ("left", "right"):
            for joint in self.robot.spec.arms.side(side).wrist:
                cost[self._v_span(joint)] = self.config.wrist_posture_cost
        return cost

    def _damping(self) -> DampingTask:
        weight = np.r_[np.zeros(6), np.full(self.model.nv - 6, self.config.step_cost**2)] + self.config.damping
        return DampingTask(np.sqrt(weight))

    def _collision_shapes(self, locked: list[int]) -> CollisionShapes:
        cfg = self.config
        model = self_collision_model(self.robot)
        return CollisionShapes(
            model, self.robot.model, locked, self.model, cfg.collision_detection, cfg.collision_parts, self.locked_pose
        )

    def limit(self, name: str) -> Limit:
        """The limit called ``name`` (``configuration``, ``velocity``, ``floor``, ...)."""
        for limit in self.limits:
            if limit.name == name:
                return limit
        raise KeyError(name)

    def upper_body_tasks(self) -> tuple[str, ...]:
        """Tasks (SMPL joints) whose frame the upper body moves: those ``solve_upper_body`` can change."""
        kin = self.kinematics
        return tuple(n for n, f in self.frames.items() if kin.support[kin.index(f), self._upper_v].any())

    def _standing(self) -> np.ndarray:
        """(nq,) the standing pose (``retarget.stand_pose``; zero elsewhere), the base at the origin."""
        q = pin.neutral(self.model)
        for joint, value in self.robot.spec.stand_pose.items():
            if self.model.existJointName(joint):
                q[self._q_span(joint)] = value
        return q

    def initial_q(self, targets: IkTargets) -> np.ndarray:
        """(nq,) the standing pose at the pelvis target of frame 0: where frame 0 converges from."""
        q = self._standing()
        q[:3] = targets.positions["pelvis"][0]
        rot = targets.rotations["pelvis"][0] @ self.frame_tasks.neutral["pelvis"]
        q[3:7] = pin.Quaternion(rot).coeffs()  # xyzw
        return q

    def _solver(
        self, targets: IkTargets, mode: str, body: Body | None = None, tasks: tuple[Task, ...] = ()
    ) -> FrameSolver:
        """A solver of ``targets`` with the retargeter's tasks and ``tasks`` besides."""
        return FrameSolver(self, self.frame_tasks.stack(targets), 1.0 / targets.fps, mode, body or Body(), tasks)

    # ---- the three sweeps --------------------------------------------------------------------
    def solve(self, targets: IkTargets, q0: np.ndarray | None = None, progress: Progress | None = None) -> IkSolution:
        """Every frame; ``q0`` (nq,) warm-starts frame 0 (else it converges from the standing pose)."""
        return self._every(self._solver(targets, "solve"), q0, self.initial_q(targets), progress)

    def resolve(
        self, targets: IkTargets, reference: IkSolution, changed: np.ndarray, q0: np.ndarray | None = None
    ) -> IkSolution:
        """Only the frames whose targets changed (``changed`` (T,) bool), each run warm-started from the
        reference frame before it and continued until the new solution rejoins ``reference``."""
        solver = self._solver(targets, "resolve")
        return self._runs(solver, Output.of(reference), np.asarray(changed, dtype=bool), q0, self.initial_q(targets))

    def solve_upper_body(
        self,
        targets: IkTargets,
        hold: np.ndarray,
        changed: np.ndarray | None = None,
        *,
        separate: bool = False,
        stay: float = 0.0,
    ) -> IkSolution:
        """Waist, head and arms solved again; floating base and legs follow ``hold`` (T, nq) exactly.

        With ``changed`` (T,) bool, only those frames (and the frames after each run until the
        solution rejoins ``hold``) are solved; the others keep ``hold``. For legs that are not those
        the upper body was solved with (re-planned by the dynamics filter): ``separate`` pulls links
        the held legs move inside the self-collision limit's safety distance back out
        (``held_tasks``), ``stay`` [cost]/[rad] pulls every body joint towards ``hold``, so that the
        motion changes only as much as its targets and limits ask.
        """
        body = HeldBody(hold, self._held_q, self._upper_v)
        tasks = self.held_tasks if separate else ()
        if stay > 0.0:
            cost = np.r_[np.zeros(6), np.full(self.model.nv - 6, stay)]
            tasks = (*tasks, TrajectoryPostureTask(self.model, cost, hold))
        solver = self._solver(targets, "solve_upper_body", body, tasks)
        if changed is None:
            return self._every(solver, hold[0], hold[0])
        return self._runs(solver, Output.of(self.placements(hold)), np.asarray(changed, dtype=bool), hold[0], hold[0])

    def _every(
        self, solver: FrameSolver, q0: np.ndarray | None, initial: np.ndarray, progress: Progress | None = None
    ) -> IkSolution:
        """Every frame in order, frame 0 from ``q0`` or converged from ``initial`` (nq,)."""
        kin, n = self.kinematics, solver.targets.num_frames
        out = Output(n, self.model.nq, len(kin.frames))
        ideal = solver.first(q0, initial)
        for t in range(n):
            if t:
                ideal = solver.frame(t, ideal)
            out.set(t, kin, ideal)
            if progress is not None:
                progress(t + 1, n)
        return out.solution(self.joint_names, kin.frames, solver.steps)

    def _runs(
        self, solver: FrameSolver, out: Output, changed: np.ndarray, q0: np.ndarray | None, initial: np.ndarray
    ) -> IkSolution:
        """The frames of ``changed`` solved again in ``out``, each run from the frame before it (frame 0
        from ``q0``, or converged from ``initial``) until the solution rejoins ``out``."""
        kin, n, t = self.kinematics, len(changed), 0
        while t < n:
            if not changed[t]:
                t += 1
                continue
            if t == 0:
                ideal = solver.first(q0, initial)
            else:
                for k in range(max(t - 2, 0), t):  # the speed into the run
                    solver.remember(k, out.q[k])
                kin.update(out.q[t - 1])
                ideal = solver.frame(t, out.ideal[t - 1])
            while True:
                rejoined = not changed[t] and out.rejoins(t, kin.q, ideal, self.config)
                out.set(t, kin, ideal)
                t += 1
                if rejoined or t == n:
                    break
                ideal = solver.frame(t, ideal)
        return out.solution(self.joint_names, kin.frames, solver.steps)

    def placements(self, q: np.ndarray) -> IkSolution:
        """The configurations ``q`` (T, nq) as a solution, with their frame placements."""
        kin = self.kinematics
        pos = np.empty((len(q), len(kin.frames), 3))
        rot = np.empty((len(q), len(kin.frames), 3, 3))
        for t, qt in enumerate(q):
            kin.update(qt)
            pos[t], rot[t] = kin.pos, kin.rot
        q = np.array(q, dtype=float)
        return IkSolution(q, self.joint_names, kin.frames, pos, rot, ideal=q)


__all__ = ["IkFailure", "IkSolution", "Retargeter"]
