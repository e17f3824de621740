"""Per-frame inverse kinematics with pink, warm-started from the previous frame.

The finger joints are locked (the hands are the editing stage's business), so the QP has the
floating base plus 32 body joints. Configuration limits and velocity limits at the motion's fps
are enforced by pink; targets come from ``IkTargets``.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import pink
from pink.limits import ConfigurationLimit, VelocityLimit
from pink.tasks import FrameTask, PostureTask

from harmon.errors import HarmonError
from harmon.retarget.targets import ORIENTATION_TASKS, POSITION_TASKS, IkTargets
from harmon.robots.model import RobotModel

log = logging.getLogger(__name__)

POSTURE_COST = 1e-2  # [cost] / [rad]
SOLVER = "daqp"
WARMUP_ITERATIONS = 60  # iterations at frame 0, starting from the standing pose
ITERATIONS = 2  # iterations per later frame, each a fraction of the frame's time step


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
        self.limits = [ConfigurationLimit(self.model), VelocityLimit(self.model)]
        self._neutral_rot = self._neutral_rotations()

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
    ) -> IkSolution:
        """Joint trajectory tracking ``targets``; ``q0`` (nq,) warm start for frame 0."""
        n = targets.num_frames
        dt = 1.0 / targets.fps
        tasks, posture = self._tasks()
        q = self.initial_q(targets) if q0 is None else np.array(q0, dtype=float)
        posture_target = pin.neutral(self.model)
        posture.set_target(posture_target)
        configuration = pink.Configuration(self.model, self.model.createData(), q)
        all_tasks = [*tasks.values(), posture]
        out = np.empty((n, self.model.nq))
        for t in range(n):
            for name, task in tasks.items():
                rot = targets.rotations.get(name)
                rot = (rot[t] @ self._neutral_rot[name]) if rot is not None else np.eye(3)
                pos = targets.positions[name][t] if name in targets.positions else np.zeros(3)
                task.set_target(pin.SE3(rot, pos))
            iterations = WARMUP_ITERATIONS if (t == 0 and q0 is None) else ITERATIONS
            # at frame 0 there is no previous frame: velocity limits would only slow convergence
            step = dt / ITERATIONS
            limits = self.limits if t > 0 else self.limits[:1]
            for _ in range(iterations):
                try:
                    v = pink.solve_ik(configuration, all_tasks, step, solver=SOLVER, limits=limits, safety_break=False)
                except Exception as exc:  # pink raises several types; keep the frame in the error
                    raise IkFailure(t, str(exc)) from exc
                configuration.integrate_inplace(v, step)
            out[t] = configuration.q
            if progress is not None:
                progress(t + 1, n)
        return IkSolution(q=out, joint_names=self.joint_names)
