"""The standing centre of mass, planned on the linear inverted pendulum (placo ``LIPM``).

One QP over the segment, in pendulum steps of ``balance_dt``: the pendulum starts at the measured
centre of mass and velocity; at every step its ZMP ``p = c - c'' / omega^2`` stays inside that
step's support polygon (hard) and its centre of mass inside the hull of both feet (soft,
``SOFT_POLYGON_WEIGHT``: this keeps a long horizon from drifting off on the pendulum's unstable
mode, which the solver's accuracy may otherwise let through), its centre of mass tracks the balanced reference (soft, weight 1),
its ZMP stays near the reference too (soft, ``ZMP_WEIGHT``: no bang-bang between polygon edges),
and it comes to rest at the end. This is ZMP preview control (Kajita et al. 2003) as a
finite-horizon QP on the pendulum's jerk, the same formulation as placo's walking pattern generator.
Where the hard polygons cannot be met (the robot already moving out of its support), or the
solution leaves them anyway (a long horizon can defeat the solver's accuracy), they are made soft
and the plan is solved again; failing that, the balanced reference is followed without dynamics.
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
BOUND_EVERY = 1  # pendulum steps between two centre-of-mass bounds
VALID_ZMP_M = 0.05  # [m] a plan whose ZMP leaves its polygons by more is not used
VALID_COM_M = 0.3  # [m] nor one whose centre of mass strays this far from the reference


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
    bounds: list[np.ndarray] | None = None,
) -> Pendulum:
    """Pendulum from ``com`` / ``com_velocity`` (3,) tracking ``reference`` (n, 2) [m] sampled at
    ``rate`` [Hz], ZMP inside ``polygons`` (n of (K, 2) counter-clockwise), at ``height`` [m];
    the centre of mass kept inside ``bounds`` (the same form; default ``polygons``)."""
    bounds = bounds if bounds is not None else polygons
    duration = (len(reference) - 1) / rate
    steps = max(int(np.ceil(duration / config.balance_dt)), 1)
    dt = max(duration, config.balance_dt) / steps
    omega2 = GRAVITY / max(height, 0.1)
    for hard in (True, False):
        try:
            trajectory = _solve(com, com_velocity, reference, polygons, bounds, rate, steps, dt, omega2, hard)
        except RuntimeError as error:  # placo's QPError
            log.debug("standing balance plan (hard supports %s) failed: %s", hard, error)
            continue
        outside = _violation(trajectory, polygons, rate, steps, dt, omega2)
        astray = max(
            float(
                np.linalg.norm(
                    np.asarray(trajectory.pos(k * dt)) - reference[min(int(round(k * dt * rate)), len(reference) - 1)]
                )
            )
            for k in range(steps + 1)
        )
        if outside < VALID_ZMP_M and astray < VALID_COM_M:
            return Pendulum(trajectory, steps * dt)
        log.debug("standing balance plan (hard supports %s): ZMP %.3f m out, CoM %.3f m astray", hard, outside, astray)
    return _static(reference, rate)


def _violation(trajectory, polygons: list[np.ndarray], rate: float, steps: int, dt: float, omega2: float) -> float:
    """[m] how far the plan's ZMP goes outside its polygons (a long horizon can defeat the solver)."""
    worst = 0.0
    for k in range(1, steps + 1):
        polygon = polygons[min(int(round(k * dt * rate)), len(polygons) - 1)]
        zmp = np.asarray(trajectory.pos(k * dt)) - np.asarray(trajectory.acc(k * dt)) / omega2
        edges = np.roll(polygon, -1, axis=0) - polygon
        outward = np.column_stack([edges[:, 1], -edges[:, 0]]) / np.linalg.norm(edges, axis=1, keepdims=True)
        worst = max(worst, float(np.max(np.einsum("kd,kd->k", zmp[None] - polygon, outward))))
    return worst if np.isfinite(worst) else np.inf


@dataclass
class _Reference:
    """The balanced reference itself, held without dynamics: the last resort of :func:`plan_balance`."""

    reference: np.ndarray  # (n, 2) [m]
    rate: float

    def _at(self, t: float) -> np.ndarray:
        x = np.clip(t * self.rate, 0, len(self.reference) - 1)
        return np.array([np.interp(x, np.arange(len(self.reference)), self.reference[:, i]) for i in range(2)])

    def pos(self, t: float) -> np.ndarray:
        return self._at(t)

    def vel(self, t: float) -> np.ndarray:
        return np.zeros(2)

    def acc(self, t: float) -> np.ndarray:
        return np.zeros(2)


def _static(reference: np.ndarray, rate: float) -> Pendulum:
    log.warning("standing balance plan failed; following the balanced reference without dynamics")
    return Pendulum(_Reference(reference, rate), (len(reference) - 1) / rate)


def _solve(com, com_velocity, reference, polygons, bounds, rate, steps, dt, omega2, hard: bool):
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
        if k % BOUND_EVERY == 0 or k == steps:  # every few steps is enough to stop a drift, and cheap
            around = [np.asarray(p, float) for p in bounds[i][::-1]]
            bounded = problem.add_constraint(placo.PolygonConstraint.in_polygon_xy(lipm.pos(k), around, 0.0))
            bounded.configure("soft", SOFT_POLYGON_WEIGHT)
        problem.add_constraint(lipm.pos(k) == reference[i]).configure("soft", 1.0)
        problem.add_constraint(lipm.zmp(k, omega2) == reference[i]).configure("soft", ZMP_WEIGHT)
    problem.add_constraint(lipm.vel(steps) == np.zeros(2)).configure("soft", REST_WEIGHT)
    problem.add_constraint(lipm.acc(steps) == np.zeros(2)).configure("soft", REST_WEIGHT)
    problem.solve()
    return lipm.get_trajectory()
