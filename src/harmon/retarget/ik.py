"""Per-frame inverse kinematics with pink, warm-started from the previous frame.

The finger joints are locked (the hands are the editing stage's business), so the QP has the
floating base plus 32 body joints. Configuration limits and velocity limits at the motion's fps
are enforced in the QP (the latter over the whole frame, see ``FrameVelocityLimit``); targets come
from ``IkTargets``.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import pink
from pink.limits import ConfigurationLimit
from pink.tasks import FrameTask, PostureTask

from harmon.errors import HarmonError
from harmon.retarget.frame_velocity_limit import FrameVelocityLimit
from harmon.retarget.targets import ORIENTATION_TASKS, POSITION_TASKS, IkTargets
from harmon.robots.model import RobotModel

log = logging.getLogger(__name__)

POSTURE_COST = 1e-2  # [cost] / [rad]
SOLVER = "daqp"
WARMUP_ITERATIONS = 60  # iterations at frame 0, starting from the standing pose
MAX_ITERATIONS = 3  # iterations per later frame; the first alone usually suffices
TOLERANCE = 0.02  # [m] a frame stops iterating once the end points below are this close
CONVERGENCE_TASKS = ("pelvis", "l_wrist", "r_wrist", "l_ankle", "r_ankle")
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
        hands = [*robot.spec.groups["left_hand"], *robot.spec.groups["right_hand"]]
        locked = [full.getJointId(n) for n in robot.joint_names if n in robot.mimic_joints or n in hands]
        self.model: pin.Model = pin.buildReducedModel(full, locked, pin.neutral(full))
        self.joint_names = tuple(self.model.names[i] for i in range(2, self.model.njoints))
        self.frames = {n: robot.spec.retarget_frames[n] for n in set(POSITION_TASKS) | set(ORIENTATION_TASKS)}
        self.configuration_limit = ConfigurationLimit(self.model)
        self._neutral_rot = self._neutral_rotations()
        self._frame_ids = {n: self.model.getFrameId(f) for n, f in self.frames.items()}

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
        return tasks, posture

    @staticmethod
    def _step(configuration: pink.Configuration, tasks: list, dt: float, limits: list, frame: int) -> None:
        try:
            v = pink.solve_ik(configuration, tasks, dt, solver=SOLVER, limits=limits, safety_break=False)
        except Exception as exc:  # pink raises several types; keep the frame in the error
            raise IkFailure(frame, str(exc)) from exc
        configuration.integrate_inplace(v, dt)

    def _converged(self, configuration: pink.Configuration, tasks: dict[str, FrameTask]) -> bool:
        data = configuration.data
        for name in CONVERGENCE_TASKS:
            here = data.oMf[self._frame_ids[name]].translation
            if np.sum((here - tasks[name].transform_target_to_world.translation) ** 2) > TOLERANCE**2:
                return False
        return True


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
        start: int = 0,
        until: int = 0,
    ) -> IkSolution:
        """Joint trajectory tracking ``targets``; ``q0`` (nq,) warm start for frame 0.

        With ``reference`` (T, nq), an earlier solution, only frames from ``start`` on are solved
        again, warm-started from ``reference[start - 1]``; from frame ``until`` on, solving stops as
        soon as the new solution rejoins the reference, whose remaining frames are kept.
        """
        n = targets.num_frames
        dt = 1.0 / targets.fps
        tasks, posture = self._tasks()
        if reference is not None and start > 0:
            q = np.array(reference[start - 1], dtype=float)
        else:
            start = 0
            q = self.initial_q(targets) if q0 is None else np.array(q0, dtype=float)
        posture_target = pin.neutral(self.model)
        posture.set_target(posture_target)
        configuration = pink.Configuration(self.model, self.model.createData(), q)
        all_tasks = [*tasks.values(), posture]
        out = np.empty((n, self.model.nq))
        frame_limit = FrameVelocityLimit(self.model, dt)
        limits = [self.configuration_limit, frame_limit]
        if start > 0:
            out[:start] = reference[:start]
        # soles are kept level while the foot is on or just above the floor
        level = {name: targets.level_sole(name) for name in ("l_ankle", "r_ankle")}
        for t in range(start, n):
            for name, mask in level.items():
                if mask is not None:
                    tasks[name].set_orientation_cost(ORIENTATION_TASKS[name] if mask[t] else 0.0)
            for name, task in tasks.items():
                rot = targets.rotations.get(name)
                rot = (rot[t] @ self._neutral_rot[name]) if rot is not None else np.eye(3)
                pos = targets.positions[name][t] if name in targets.positions else np.zeros(3)
                task.set_target(pin.SE3(rot, pos))
            if t == 0 and q0 is None and start == 0:
                # no previous frame: converge from the standing pose, velocity limits do not apply
                for _ in range(WARMUP_ITERATIONS):
                    self._step(configuration, all_tasks, dt, [self.configuration_limit], t)
            else:
                frame_limit.begin_frame(configuration.q)
                for _ in range(MAX_ITERATIONS):
                    self._step(configuration, all_tasks, dt, limits, t)
                    if self._converged(configuration, tasks):
                        break
            out[t] = configuration.q
            if progress is not None:
                progress(t + 1, n)
            if reference is not None and t >= until and np.max(np.abs(out[t] - reference[t])) < REJOIN_TOLERANCE:
                out[t + 1 :] = reference[t + 1 :]
                break
        return IkSolution(q=out, joint_names=self.joint_names)
