"""The whole-body controller: task-space inverse dynamics with placo's ``DynamicsSolver``.

Each control step solves one QP for the joint accelerations and the contact wrenches, whose torques
``tau = M qdd + h - J_c^T f`` go to the motors. Constraints (hard): the floating base is unactuated,
each standing foot keeps a zero acceleration (while walking, less a braking of any slip) and pushes
on the floor through a unilateral planar contact (its centre of pressure inside the contact
rectangle, the force inside the friction pyramid), the torques stay inside the URDF efforts, the
joint speeds inside the URDF velocity limits, the joints brake before their position limits. Tasks
(soft, weighted; gains from the spec's ``[execution.whole_body]``):

- the centre of mass follows its reference (position, velocity, feed-forward acceleration);
- the root link keeps its pitch and heading; its roll is free standing (to stand on one foot a
  robot with little hip adduction, the GR1's 5 degrees, must tilt its pelvis) and drawn back to
  level weakly while walking (left free, the tilt builds up step after step in a long walk);
- a swinging foot follows its trajectory;
- waist, head and arms follow the upper-body joint targets;
- the legs are drawn toward a posture (weakly while walking; standing, the motion's own legs).

Where the QP has no solution (a joint already past its braking curve), it is solved again without
the joint-limit braking, then without any limit (the torques are then clipped); each fallback is
counted in :attr:`WholeBodyController.fallbacks`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.physics.control_model import SOLE_FRAMES, TRUNK_FRAME, ControlModel
from harmon.robots.spec_parts import WholeBody

LIMIT_MARGIN = 1e-3  # [rad] a joint within this of its limit is seen on it
MOMENT_WEIGHT = 1e-3  # contact moments cost a little: the centre of pressure prefers the middle


@dataclass
class FootTarget:
    pose: np.ndarray  # (4, 4) sole frame in the world
    velocity: np.ndarray  # (3,) [m/s] of the sole frame
    contact: bool  # standing: a planar contact that does not move


@dataclass
class Targets:
    com: np.ndarray  # (3,) [m]
    com_velocity: np.ndarray  # (3,) [m/s]
    com_acceleration: np.ndarray  # (3,) [m/s^2]
    trunk: np.ndarray  # (3, 3) root link orientation in the world
    feet: dict[str, FootTarget]  # "left" / "right"
    joints: dict[str, tuple[float, float]]  # upper-body joint -> (position [rad], velocity [rad/s])
    posture: dict[str, float]  # leg joint -> [rad]
    posture_weight: float = 1e-3
    walking: bool = False  # the walking pattern generator drives the legs


@dataclass
class WholeBodyController:
    control: ControlModel
    gains: WholeBody
    config: PhysicsConfig
    fallbacks: dict[str, int] = field(
        default_factory=lambda: {"no_joint_limits": 0, "no_torque_limits": 0, "failed": 0}
    )

    def __post_init__(self) -> None:
        import placo

        robot = self.control.placo
        solver = placo.DynamicsSolver(robot)
        solver.dt = self.config.timestep
        solver.mask_fbase(False)
        solver.enable_torque_limits(True)
        solver.enable_joint_limits(True)
        solver.enable_velocity_limits(True)
        for joint in self.control.joints:
            solver.set_qdd_safe(joint, self.config.qdd_safe)
        g = self.gains
        self._com = solver.add_com_task(np.zeros(3))
        self._com.configure("com", "soft", g.com_weight)
        self._com.kp = g.com_kp
        self._trunk = solver.add_orientation_task(TRUNK_FRAME, np.eye(3))
        self._trunk.configure("trunk", "soft", g.trunk_weight)
        self._trunk.kp = g.trunk_kp
        self._trunk.mask.set_axises("yz", "local")  # pitch and heading; the roll is the legs'
        self._roll = solver.add_orientation_task(TRUNK_FRAME, np.eye(3))
        self._roll.kp = g.trunk_kp
        self._roll.mask.set_axises("x", "local")  # the roll, weakly: back to level where the legs allow
        self._walking_now: bool | None = None
        self._stance_kd = 0.0
        self._feet: dict[str, Any] = {}
        self._contacts: dict[str, Any] = {}
        self._standing: dict[str, bool] = {}
        for side, frame in SOLE_FRAMES.items():
            task = solver.add_frame_task(frame, np.eye(4))
            contact = solver.add_planar_contact(task)
            rect = self.control.supports[side].contact
            contact.length, contact.width = rect.length, rect.width
            contact.mu = g.friction
            contact.weight_moments = MOMENT_WEIGHT
            contact.weight_tangentials = g.tangential_weight  # the feet do not squeeze the floor
            self._feet[side], self._contacts[side] = task, contact
            self._set_standing(side, True)
        self._upper = solver.add_joints_task()
        self._upper.configure("upper_body", "soft", g.joint_weight)
        self._upper.kp = g.joint_kp
        self._posture = solver.add_joints_task()
        self._posture.configure("posture", "soft", g.posture_weight)
        self._posture.kp = g.posture_kp
        self._posture_weight = g.posture_weight
        self.solver = solver
        self._last = np.zeros(len(self.control.joints))
        model = robot.model
        margin = LIMIT_MARGIN
        self._limits = (model.lowerPositionLimit[7:] + margin, model.upperPositionLimit[7:] - margin)

    def _set_standing(self, side: str, standing: bool) -> None:
        """A standing foot: hard, no feedback (zero acceleration); a swinging one: soft tracking."""
        if self._standing.get(side) == standing:
            return
        task, g = self._feet[side], self.gains
        position, orientation = task.position(), task.orientation()
        if standing:
            position.configure(f"{side}_foot_position", "hard", 1.0)
            orientation.configure(f"{side}_foot_orientation", "hard", 1.0)
            kps = (0.0, g.stance_kp)  # stays where it is (a slip braked while walking); rolls back flat
        else:
            position.configure(f"{side}_foot_position", "soft", g.swing_weight)
            orientation.configure(f"{side}_foot_orientation", "soft", g.swing_weight)
            kps = (g.swing_kp, g.swing_kp)
        for sub, kp in zip((position, orientation), kps, strict=True):
            sub.kp, sub.kd = kp, 2.0 * np.sqrt(kp)
        self._contacts[side].active = standing
        self._standing[side] = standing

    def _walking(self, walking: bool) -> None:
        """While walking the root link's roll is drawn back to level and a standing foot's slip is
        braked (left alone, both build up step after step); standing, neither (a one-leg stance on
        a narrow sole balances by tilting the pelvis)."""
        if walking == self._walking_now:
            return
        g = self.gains
        self._roll.configure("trunk_roll", "soft", max(g.trunk_roll_weight if walking else 0.0, 1e-9))
        self._upper.configure("upper_body", "soft", g.joint_weight_walking if walking else g.joint_weight)
        self._stance_kd = g.stance_kd if walking else 0.0
        self._walking_now = walking

    def torques(self, q: np.ndarray, qd: np.ndarray, targets: Targets) -> np.ndarray:
        """(A,) [N m] motor torques for the state ``(q, qd)`` (placo layout) and ``targets``."""
        robot = self.control.placo
        robot.state.q, robot.state.qd = self._inside_limits(q, qd)
        robot.update_kinematics()
        self._com.target_world = targets.com
        self._com.dtarget_world = targets.com_velocity
        self._com.ddtarget_world = targets.com_acceleration
        self._trunk.R_world_frame = targets.trunk
        self._roll.R_world_frame = targets.trunk
        self._walking(targets.walking)
        for side, foot in targets.feet.items():
            self._set_standing(side, foot.contact)
            if foot.contact:
                self._feet[side].position().kd = self._stance_kd
            task = self._feet[side]
            task.T_world_frame = foot.pose
            task.position().dtarget_world = np.zeros(3) if foot.contact else foot.velocity
        for joint, (position, velocity) in targets.joints.items():
            self._upper.set_joint(joint, position, velocity, 0.0)
        self._posture.set_joints(targets.posture)
        if targets.posture_weight != self._posture_weight:
            self._posture.configure("posture", "soft", targets.posture_weight)
            self._posture_weight = targets.posture_weight
        self._last = self._solve()
        return self._last

    def _inside_limits(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """A joint resting on its stop (MuJoCo lets it press a hair past) is seen at the limit, not
        moving further: placo's braking would otherwise demand a push back it may not have torque for."""
        lower, upper = self._limits
        joints = q[7:]
        over, under = joints > upper, joints < lower
        if not (over.any() or under.any()):
            return q, qd
        q, qd = q.copy(), qd.copy()
        q[7:] = np.clip(joints, lower, upper)
        speed = qd[6:]
        speed[(over & (speed > 0)) | (under & (speed < 0))] = 0.0
        return q, qd

    def _solve(self) -> np.ndarray:
        solver, efforts = self.solver, self.control.efforts
        result = solver.solve(False)
        if result.success:
            return result.tau[6:]
        solver.enable_joint_limits(False)
        result = solver.solve(False)
        solver.enable_joint_limits(True)
        if result.success:
            self.fallbacks["no_joint_limits"] += 1
            return result.tau[6:]
        solver.enable_torque_limits(False)
        solver.enable_joint_limits(False)
        solver.enable_velocity_limits(False)
        result = solver.solve(False)
        solver.enable_torque_limits(True)
        solver.enable_joint_limits(True)
        solver.enable_velocity_limits(True)
        if result.success:
            self.fallbacks["no_torque_limits"] += 1
            return np.clip(result.tau[6:], -efforts, efforts)
        self.fallbacks["failed"] += 1
        return self._last
