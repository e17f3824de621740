"""The standing centre of mass, planned on the linear inverted pendulum (placo ``LIPM``).

One QP over the segment, in pendulum steps of ``balance_dt``: the pendulum starts at the measured
centre of mass and velocity; at every step its ZMP ``p = c - c'' / omega^2`` stays inside that
step's support polygon (hard), its centre of mass tracks the balanced reference (soft, weight 1),
its ZMP stays near the reference too (soft, ``ZMP_WEIGHT``: no bang-bang between polygon edges),
and it comes to rest at the end. This is ZMP preview control (Kajita et al. 2003) as a
finite-horizon QP on the pendulum's jerk, the same formulation as placo's walking pattern generator.
Where the hard polygons cannot be met (the robot already moving out of its support), they are made
soft and the plan is solved again.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any

import numpy as np

from harmon.execute.physics.config import PhysicsConfig

log = logging.getLogger(__name__)

GRAVITY = 9.81  # [m/s^2]
ZMP_WEIGHT = 0.1
REST_WEIGHT = 10.0
SOFT_POLYGON_WEIGHT = 1e3


@dataclass
class Pendulum:
    """A planned pendulum trajectory: :meth:`at` gives position, velocity, acceleration (2,) each."""

    trajectory: Any  # placo.LIPMTrajectory
    duration: float  # [s]

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        t = float(np.clip(t, 0.0, self.duration))
        tr = self.trajectory
        return np.asarray(tr.pos(t)), np.asarray(tr.vel(t)), np.asarray(tr.acc(t))


def plan_balance(
    com: np.ndarray,
    com_velocity: np.ndarray,
    reference: np.ndarray,
    polygons: list[np.ndarray],
    rate: float,
    height: float,
    config: PhysicsConfig,
) -> Pendulum:
    """Pendulum from ``com`` / ``com_velocity`` (3,) tracking ``reference`` (n, 2) [m] sampled at
    ``rate`` [Hz], ZMP inside ``polygons`` (n of (K, 2) counter-clockwise), at ``height`` [m]."""
    duration = (len(reference) - 1) / rate
    steps = max(int(np.ceil(duration / config.balance_dt)), 1)
    dt = max(duration, config.balance_dt) / steps
    omega2 = GRAVITY / max(height, 0.1)
    for hard in (True, False):
        try:
            return Pendulum(_solve(com, com_velocity, reference, polygons, rate, steps, dt, omega2, hard), steps * dt)
        except RuntimeError as error:  # placo's QPError
            if not hard:
                raise
            log.debug("standing balance plan infeasible with hard supports (%s); soft supports", error)
    raise AssertionError("unreachable")


def _solve(com, com_velocity, reference, polygons, rate, steps, dt, omega2, hard: bool):
    import placo

    problem = placo.Problem()
    lipm = placo.LIPM(
        problem, dt, steps, 0.0, np.asarray(com[:2], float), np.asarray(com_velocity[:2], float), np.zeros(2)
    )
    for k in range(1, steps + 1):
        i = min(int(round(k * dt * rate)), len(reference) - 1)
        clockwise = [np.asarray(p, float) for p in polygons[i][::-1]]  # placo's polygons run clockwise
        inside = problem.add_constraint(placo.PolygonConstraint.in_polygon_xy(lipm.zmp(k, omega2), clockwise, 0.0))
        if not hard:
            inside.configure("soft", SOFT_POLYGON_WEIGHT)
        problem.add_constraint(lipm.pos(k) == reference[i]).configure("soft", 1.0)
        problem.add_constraint(lipm.zmp(k, omega2) == reference[i]).configure("soft", ZMP_WEIGHT)
    problem.add_constraint(lipm.vel(steps) == np.zeros(2)).configure("soft", REST_WEIGHT)
    problem.add_constraint(lipm.acc(steps) == np.zeros(2)).configure("soft", REST_WEIGHT)
    problem.solve()
    return lipm.get_trajectory()
