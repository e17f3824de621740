"""A walk as placo's ``WalkPatternGenerator`` plans it: the centre of mass by ZMP planning on the
linear inverted pendulum, swing-foot trajectories, supports and the trunk heading.

The pattern generator (Rhoban's placo) solves one QP over the whole walk: the CoM of a linear
inverted pendulum at constant height whose ZMP stays inside each support polygon (the
:class:`~harmon.execute.physics.support.FootSupport` ``zmp`` rectangle of the standing foot, their
hull in double support) and close to its centre, ending at rest over the last double support — ZMP
preview control (Kajita et al. 2003) written as a finite-horizon QP on the pendulum's jerk. Swing
feet follow cubic trajectories up to ``step_height``.

Where no pendulum keeps its ZMP inside every support (a walk starting with the centre of mass far
off), the plan is made again with placo's soft ZMP constraints. Two things placo's plan leaves to
the controller, handled in :meth:`WalkPlan.sample`:

- the ZMP of the plan leaves the old support foot at the first pendulum sample after lift-off, not
  at the lift-off itself; a foot therefore stays down until the planned ZMP is inside the other
  foot's region (at most one pendulum step, 0.04 s);
- the CoM height: lowered to the walking height (the robot's CoM with its knees at the spec's
  ``walking.knee_bend``) during the first double support and raised back during the last one.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from harmon.execute.physics.control_model import ControlModel
from harmon.execute.physics.footsteps import Footstep
from harmon.geometry import rot_z
from harmon.robots.spec_parts import Walking

log = logging.getLogger(__name__)

GRAVITY = 9.81  # [m/s^2]
PENDULUM_STEPS = 10  # pendulum samples per single support


@dataclass(frozen=True)
class WalkSample:
    com: np.ndarray  # (3,) [m]
    com_velocity: np.ndarray  # (3,) [m/s]
    com_acceleration: np.ndarray  # (3,) [m/s^2]
    feet: dict[str, np.ndarray]  # side -> (4, 4) foot frame (ZMP region centre) in the world
    feet_velocity: dict[str, np.ndarray]  # side -> (3,) [m/s]
    standing: dict[str, bool]  # side -> the foot is down
    trunk: np.ndarray  # (3, 3) planned trunk orientation (heading only)


class WalkPlan:
    """The planned walk from ``start`` [s] (sim time) through ``footsteps``."""

    def __init__(
        self,
        control: ControlModel,
        limits: Walking,
        footsteps: list[Footstep],
        start: float,
        com: np.ndarray,
    ) -> None:
        import placo

        self.control, self.limits, self.start = control, limits, start
        self.com_stand = float(com[2])
        self.com_walk = control.walk_height
        params = placo.HumanoidParameters()
        params.single_support_duration = limits.single_support_s
        params.single_support_timesteps = PENDULUM_STEPS
        params.double_support_ratio = limits.double_support_s / limits.single_support_s
        params.startend_double_support_ratio = limits.start_s / limits.single_support_s
        params.walk_com_height = self.com_walk
        params.walk_foot_height = limits.length("step_height")
        params.walk_trunk_pitch = 0.0
        params.walk_foot_rise_ratio = 0.2
        zmp = control.supports["left"].zmp
        params.foot_length, params.foot_width = zmp.length, zmp.width
        params.zmp_margin = 0.0
        self._params = params  # the pattern generator keeps a reference
        steps = placo.Footsteps()
        for step in footsteps:
            steps.append(_placo_footstep(placo, step, zmp.width, zmp.length))
        supports = placo.FootstepsPlanner.make_supports(steps, start, True, params.has_double_support(), True)
        self._generator = placo.WalkPatternGenerator(control.placo, params)
        start_com = np.array([com[0], com[1], self.com_walk])
        try:
            self.trajectory = self._generator.plan(supports, start_com, start)
        except RuntimeError:  # no pendulum keeps its ZMP inside every support: let it leave them a little
            self._generator.soft = True
            self.trajectory = self._generator.plan(supports, start_com, start)
            log.info("walk at %.2f s planned with soft ZMP supports", start)
        self.end = float(self.trajectory.t_end)
        self.omega = np.sqrt(GRAVITY / self.com_walk)
        self.steps = len(footsteps) - 2
        self._sides = {"left": placo.HumanoidRobot_Side.left, "right": placo.HumanoidRobot_Side.right}

    def sample(self, t: float) -> WalkSample:
        traj = self.trajectory
        t = float(np.clip(t, self.start, self.end - 1e-6))
        both = traj.support_is_both(t)
        support = None if both else ("left" if traj.support_side(t) == self._sides["left"] else "right")
        feet = {"left": np.asarray(traj.get_T_world_left(t)), "right": np.asarray(traj.get_T_world_right(t))}
        standing = {side: both or side == support for side in feet}
        if support is not None:  # keep the lifting foot down until the ZMP has left it
            zmp = traj.get_p_world_ZMP(t, self.omega)
            local = np.linalg.inv(feet[support]) @ np.array([zmp[0], zmp[1], 0.0, 1.0])
            rect = self.control.supports[support].zmp
            if abs(local[0]) > 0.5 * rect.length + 1e-3 or abs(local[1]) > 0.5 * rect.width + 1e-3:
                standing = {side: True for side in feet}
        z, dz, ddz = self._com_height(t)
        com = np.asarray(traj.get_p_world_CoM(t), dtype=float).copy()
        velocity = np.asarray(traj.get_v_world_CoM(t), dtype=float).copy()
        acceleration = np.asarray(traj.get_a_world_CoM(t), dtype=float).copy()
        com[2], velocity[2], acceleration[2] = z, dz, ddz
        heading = float(np.arctan2(traj.get_R_world_trunk(t)[1, 0], traj.get_R_world_trunk(t)[0, 0]))
        return WalkSample(
            com,
            velocity,
            acceleration,
            feet,
            {side: self._foot_velocity(side, support, t) for side in feet},
            standing,
            rot_z(heading),
        )

    def _foot_velocity(self, side: str, support: str | None, t: float) -> np.ndarray:
        """(3,) [m/s] of a swinging foot; a standing one does not move (placo asks a single support)."""
        if support is None or side == support:
            return np.zeros(3)
        return np.asarray(self.trajectory.get_v_world_foot(self._sides[side], t), dtype=float)

    def _com_height(self, t: float) -> tuple[float, float, float]:
        """[m], [m/s], [m/s^2]: down over the first double support, back up over the last."""
        ramp = self.limits.start_s
        if t < self.start + ramp:
            return _blend(self.com_stand, self.com_walk, (t - self.start) / ramp, ramp)
        if t > self.end - ramp:
            return _blend(self.com_walk, self.com_stand, (t - self.end + ramp) / ramp, ramp)
        return self.com_walk, 0.0, 0.0


def _blend(a: float, b: float, x: float, duration: float) -> tuple[float, float, float]:
    """Cosine blend from ``a`` to ``b`` at phase ``x`` in [0, 1] over ``duration`` [s]."""
    x = float(np.clip(x, 0.0, 1.0))
    w = 0.5 - 0.5 * np.cos(np.pi * x)
    dw = 0.5 * np.pi * np.sin(np.pi * x) / duration
    ddw = 0.5 * np.pi**2 * np.cos(np.pi * x) / duration**2
    return a + (b - a) * w, (b - a) * dw, (b - a) * ddw


def _placo_footstep(placo, step: Footstep, width: float, length: float):
    out = placo.Footstep(width, length)
    out.side = placo.HumanoidRobot_Side.left if step.side == "left" else placo.HumanoidRobot_Side.right
    frame = np.eye(4)
    frame[:3, :3] = rot_z(float(step.pose[2]))
    frame[:2, 3] = step.pose[:2]
    out.frame = frame
    return out
