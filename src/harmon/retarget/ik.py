"""Per-frame inverse kinematics with pink, warm-started from the previous frame.

The finger joints, and any joint in no body group, are locked (the hands are the editing stage's
business), so the QP has the floating base plus the body joints (32 on the GR1). Configuration
limits and velocity limits at the motion's fps are enforced in the QP (the latter over the whole
frame, see ``FrameVelocityLimit``); targets come from ``IkTargets``.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pink
import pinocchio as pin
from pink.limits import ConfigurationLimit
from pink.tasks import FrameTask, PostureTask

from harmon.errors import HarmonError
from harmon.retarget.floor_limit import FloorLimit
from harmon.retarget.frame_velocity_limit import FrameVelocityLimit
from harmon.retarget.frozen_limit import FrozenLimit
from harmon.retarget.targets import ORIENTATION_TASKS, POSITION_TASKS, IkTargets
from harmon.robots.model import RobotModel

log = logging.getLogger(__name__)

POSTURE_COST = 1e-2  # [cost] / [rad]
WRIST_POSTURE_COST = 0.3  # [cost] / [rad]: wrists have no target; near a straight elbow their yaw
# shares an axis with the shoulder's and would otherwise spin freely
SOLVER = "daqp"
WARMUP_ITERATIONS = 60  # iterations at frame 0, starting from the standing pose
MAX_ITERATIONS = 3  # iterations per later frame; the first alone usually suffices
TOLERANCE = 0.02  # [m] a frame stops iterating once the end points below are this close
CONVERGENCE_TASKS = ("pelvis", "l_wrist", "r_wrist", "l_ankle", "r_ankle")
PROGRESS = 0.7  # stop iterating when an iteration removes less than 30 % of the remaining error
REJOIN_TOLERANCE = 1e-4  # [rad] or [m]: a partial re-solve has rejoined the earlier solution


class IkFailure(HarmonError):
    """The QP had no solution at a frame."""

    def __init__(self, frame: int, reason: str) -> None:
        self.frame = frame
        self.reason = reason
        super().__init__(f"IK failed at frame {frame}: {reason}")


@dataclass(frozen=True)
class IkSolution:
    q: np.ndarray  # (T, nq) reduced-model configurations (free-flyer xyzw + body joints)
    joint_names: tuple[str, ...]  # body joints of the reduced model, in q order


class Retargeter:
    """pink IK over a robot model with the fingers locked."""

    def __init__(self, robot: RobotModel) -> None:
        self.robot = robot
        full = robot.model
        body = {n for g in ("legs", "waist", "head", "left_arm", "right_arm") for n in robot.spec.groups[g]}
        locked = [full.getJointId(n) for n in robot.joint_names if n in robot.mimic_joints or n not in body]
        self.model: pin.Model = pin.buildReducedModel(full, locked, pin.neutral(full))
        self.joint_names = tuple(self.model.names[i] for i in range(2, self.model.njoints))
        self.frames = {n: robot.spec.retarget_frames[n] for n in dict.fromkeys([*POSITION_TASKS, *ORIENTATION_TASKS])}
        self.configuration_limit = ConfigurationLimit(self.model)
        self.floor_limit = FloorLimit(self.model, robot)
        self._neutral_rot = self._neutral_rotations()
        self._frame_ids = {n: self.model.getFrameId(f) for n, f in self.frames.items()}
        legs = [self.model.joints[self.model.getJointId(j)].idx_q for j in robot.spec.groups["legs"]]
        self._held_q = np.array([*range(7), *legs])  # configuration indices of base and legs
        self._held_v = np.array([*range(6), *(i - 1 for i in legs)])  # their tangent indices

    def _neutral_rotations(self) -> dict[str, np.ndarray]:
        data = self.model.createData()
        q = pin.neutral(self.model)
        pin.framesForwardKinematics(self.model, data, q)
        return {n: data.oMf[self.model.getFrameId(f)].rotation.copy() for n, f in self.frames.items()}

    def _tasks(self) -> tuple[dict[str, FrameTask], PostureTask]:
        tasks = {}
        for name, frame in self.frames.items():
            tasks[name] = FrameTask(
                frame,
                position_cost=POSITION_TASKS.get(name, 0.0),
                orientation_cost=ORIENTATION_TASKS.get(name, 0.0),
                lm_damping=1e-6,
            )
        posture = PostureTask(cost=POSTURE_COST)
        cost = np.full(self.model.nv - 6, POSTURE_COST)
        for side in ("left", "right"):
            for joint in self.robot.spec.arms.side(side).wrist:
                cost[self.model.joints[self.model.getJointId(joint)].idx_v - 6] = WRIST_POSTURE_COST
        posture.cost = cost
        return tasks, posture

    @staticmethod
    def _step(configuration: pink.Configuration, tasks: list, dt: float, limits: list, frame: int) -> None:
        try:
            v = pink.solve_ik(configuration, tasks, dt, solver=SOLVER, limits=limits, safety_break=False)
        except Exception as exc:  # pink raises several types; keep the frame in the error
            raise IkFailure(frame, str(exc)) from exc
        configuration.integrate_inplace(v, dt)

    def _error(self, configuration: pink.Configuration, tasks: dict[str, FrameTask]) -> float:
        """[m] largest position error among the end points that decide convergence."""
        data = configuration.data
        worst = 0.0
        for name in CONVERGENCE_TASKS:
            here = data.oMf[self._frame_ids[name]].translation
            worst = max(worst, float(np.sum((here - tasks[name].transform_target_to_world.translation) ** 2)))
        return worst**0.5

    def initial_q(self, targets: IkTargets) -> np.ndarray:
        q = pin.neutral(self.model)
        q[:3] = targets.positions["pelvis"][0]
        quat = pin.Quaternion(targets.rotations["pelvis"][0] @ self._neutral_rot["pelvis"])
        q[3:7] = quat.coeffs()  # xyzw
        return q

    def solve(
        self,
        targets: IkTargets,
        q0: np.ndarray | None = None,
        progress: Callable[[int, int], None] | None = None,
        *,
        reference: np.ndarray | None = None,
        changed: np.ndarray | None = None,
        hold: np.ndarray | None = None,
    ) -> IkSolution:
        """Joint trajectory tracking ``targets``; ``q0`` (nq,) warm start for frame 0.

        With ``reference`` (T, nq), an earlier solution, and ``changed`` (T,) bool, the frames whose
        targets changed: only those are solved again, each run warm-started from the reference frame
        before it and continued until the new solution rejoins the reference.

        With ``hold`` (T, nq), the floating base and the legs follow ``hold`` exactly and only the
        upper body is solved (the editing stage moves the arms, never the lower body).
        """
        n = targets.num_frames
        dt = 1.0 / targets.fps
        tasks, posture = self._tasks()
        posture.set_target(pin.neutral(self.model))
        q_start = self.initial_q(targets) if q0 is None else np.array(q0, dtype=float)
        configuration = pink.Configuration(self.model, self.model.createData(), q_start)
        all_tasks = [*tasks.values(), posture]
        out = np.empty((n, self.model.nq))
        frame_limit = FrameVelocityLimit(self.model, dt)
        limits = [self.configuration_limit, frame_limit, self.floor_limit]
        if hold is not None:
            limits = [self.configuration_limit, frame_limit, FrozenLimit(self.model.nv, self._held_v)]
        # soles are kept level while the foot is on or just above the floor
        level = {name: targets.level_sole(name) for name in ("l_ankle", "r_ankle")}
        partial = reference is not None and changed is not None
        next_changed = _next_true(changed) if partial else None
        solving = not partial
        t = 0
        while t < n:
            if not solving:
                nxt = int(next_changed[t])
                out[t:nxt] = reference[t:nxt]
                if nxt >= n:
                    break
                t, solving = nxt, True
                configuration.update(reference[t - 1] if t > 0 else q_start)
            for name, mask in level.items():
                tasks[name].set_orientation_cost(ORIENTATION_TASKS[name] if mask[t] else 0.0)
            for name, task in tasks.items():
                rot = targets.rotations.get(name)
                rot = (rot[t] @ self._neutral_rot[name]) if rot is not None else np.eye(3)
                task.set_target(pin.SE3(rot, targets.positions[name][t] if name in targets.positions else np.zeros(3)))
            if hold is not None:
                q = configuration.q.copy()
                q[self._held_q] = hold[t][self._held_q]
                configuration.update(q)
            if t == 0 and q0 is None and hold is None:
                # no previous frame: converge from the standing pose, velocity limits do not apply
                for _ in range(WARMUP_ITERATIONS):
                    self._step(configuration, all_tasks, dt, [self.configuration_limit], t)
            else:
                frame_limit.begin_frame(configuration.q)
                error = np.inf
                for _ in range(MAX_ITERATIONS):
                    self._step(configuration, all_tasks, dt, limits, t)
                    previous, error = error, self._error(configuration, tasks)
                    if error < TOLERANCE or error > PROGRESS * previous:
                        break  # close enough, or another iteration would not help much
            out[t] = configuration.q
            if progress is not None:
                progress(t + 1, n)
            if partial and not changed[t] and np.max(np.abs(out[t] - reference[t])) < REJOIN_TOLERANCE:
                solving = False
            t += 1
        return IkSolution(q=out, joint_names=self.joint_names)


def _next_true(mask: np.ndarray) -> np.ndarray:
    """(T,) index of the first True at or after each frame (T where there is none)."""
    n = len(mask)
    nxt = np.full(n + 1, n)
    for t in range(n - 1, -1, -1):
        nxt[t] = t if mask[t] else nxt[t + 1]
    return nxt[:n]
