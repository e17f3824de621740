"""The safety envelope: joint targets inside position, velocity and acceleration limits.

Limits come from the URDF through :class:`~harmon.robots.model.RobotModel` (``lower``,
``upper``, ``velocity``; joints whose URDF velocity is 0, the fingers, get the spec's
``execution.finger_velocity``). The URDF has no accelerations: they come from the robot spec's
``[execution]`` table (a joint's own value, else its group's, else ``execution.acceleration``),
and :class:`EnvelopeConfig` may override any group or joint. The GR1 specs' values follow from
half the URDF effort over the joint's largest own inertia (Pinocchio CRBA diagonal over the
neutral and T poses), rounded down: the waist moves the whole upper body (66 N m over ~2 kg m^2),
the shoulders the arm (38 N m over ~0.3 kg m^2), elbows and wrists much less, the head very little;
``harmon robot init`` computes the same figure for a new robot.

Mimic joints are never commanded on their own: the envelope works on the actuated joints with
limits tightened so that every mimic joint ``m * source + offset`` stays inside its own limits
too, then the mimic joints are recomputed from their sources.

The repair is a discrete second-order limiter run tick by tick. It follows the target exactly
whenever the target is feasible; otherwise each step's velocity is clamped to the intersection of
(a) the velocity limit, (b) the acceleration window around the previous velocity and (c) the speeds
from which the joint can still stop before its position limits. A target that jumps is approached
along a braking curve, so the limiter does not overshoot it. By construction every exported
finite difference is within the limits (checked again by :func:`check_envelope`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from harmon.robots.model import RobotModel
from harmon.robots.spec import UPPER_BODY_GROUPS

REL_TOL = 1e-6  # relative slack when checking finite differences against a limit


@dataclass(frozen=True)
class EnvelopeConfig:
    # group or joint -> [rad/s^2], overriding the robot spec's execution settings
    acceleration: dict[str, float] = field(default_factory=dict)
    max_slowdown: float = 2.0  # [-] most a joint's speed may slow the whole clock; beyond, clamp
    # groups whose speed may slow the clock; the others (legs: owned by the walking controller,
    # hands: default limits, harmless to lag) are only clamped
    time_scaled_groups: tuple[str, ...] = UPPER_BODY_GROUPS
    speed_margin: float = 0.95  # [-] share of velocity/acceleration limits time-scaling aims at
    # [s] Gaussian sigma on the joint samples before judging their acceleration for time-scaling, so
    # that frame-to-frame jitter of a retargeted motion (clamped by the limiter) does not slow the clock
    accel_smoothing_s: float = 0.05


@dataclass(frozen=True)
class JointLimits:
    """Limits of a set of joints, in the order of ``names``."""

    names: tuple[str, ...]
    lower: np.ndarray  # (J,) [rad]
    upper: np.ndarray  # (J,) [rad]
    velocity: np.ndarray  # (J,) [rad/s]
    acceleration: np.ndarray  # (J,) [rad/s^2]

    def subset(self, names: tuple[str, ...]) -> JointLimits:
        idx = [self.names.index(n) for n in names]
        return JointLimits(names, self.lower[idx], self.upper[idx], self.velocity[idx], self.acceleration[idx])


def robot_limits(robot: RobotModel, config: EnvelopeConfig = EnvelopeConfig()) -> JointLimits:
    """Limits of every movable joint of ``robot`` (mimic joints included), in its order."""
    spec = robot.spec
    acc = np.array([spec.execution.setting(n, spec.group_of(n), "acceleration") or 0.0 for n in robot.joint_names])
    acc[acc <= 0] = spec.default_acceleration
    for name, value in config.acceleration.items():  # groups first, then single joints
        if name in robot.spec.groups:
            acc[robot.group_indices(name)] = value
    for name, value in config.acceleration.items():
        if name not in robot.spec.groups:
            acc[robot.index(name)] = value
    return JointLimits(robot.joint_names, robot.lower.copy(), robot.upper.copy(), robot.velocity.copy(), acc)


def actuated_limits(robot: RobotModel, limits: JointLimits) -> JointLimits:
    """Limits of the actuated joints, tightened so that their mimic joints stay inside theirs."""
    names = robot.actuated_names
    out = limits.subset(names)
    lower, upper, vel, acc = out.lower.copy(), out.upper.copy(), out.velocity.copy(), out.acceleration.copy()
    for rule in robot.mimic:
        i, m = names.index(rule.source), limits.names.index(rule.joint)
        mult = rule.multiplier
        if mult == 0:
            continue
        lo, hi = sorted(((limits.lower[m] - rule.offset) / mult, (limits.upper[m] - rule.offset) / mult))
        lower[i], upper[i] = max(lower[i], lo), min(upper[i], hi)
        vel[i] = min(vel[i], limits.velocity[m] / abs(mult))
        acc[i] = min(acc[i], limits.acceleration[m] / abs(mult))
    return JointLimits(names, lower, upper, vel, acc)


def _braking_speed(distance: np.ndarray, accel: np.ndarray, dt: float) -> np.ndarray:
    """Largest speed from which steps of deceleration ``accel`` stop within ``distance``.

    Moving ``v = n a dt`` this step and decelerating by ``a dt`` each following step covers
    ``a dt^2 n (n + 1) / 2``; a fractional n adds at most ``a dt^2 / 8``, kept as margin. A
    speed of at most ``a dt`` that lands within ``distance`` can always stop on the next step,
    which lets a joint settle exactly on its limit.
    """
    step = accel * dt * dt
    d = np.maximum(distance - step / 8.0, 0.0)
    n = 0.5 * (np.sqrt(1.0 + 8.0 * d / step) - 1.0)
    one_step = np.minimum(np.maximum(distance, 0.0) / dt, accel * dt)
    return np.maximum(n * accel * dt, one_step)


def limit_trajectory(targets: np.ndarray, rate: float, limits: JointLimits) -> np.ndarray:
    """(N, J) [rad] trajectory closest to ``targets`` (N, J) that stays inside ``limits``.

    Starts at rest at the first target (clipped into the position limits).
    """
    dt = 1.0 / rate
    lower, upper, vmax, amax = limits.lower, limits.upper, limits.velocity, limits.acceleration
    ref = np.clip(np.asarray(targets, dtype=np.float64), lower, upper)
    out = np.empty_like(ref)
    if len(ref) == 0:
        return out
    pos, vel = ref[0].copy(), np.zeros(ref.shape[1])
    out[0] = pos
    approach = 0.5 * amax  # braking toward a moving target leaves half the acceleration to follow it
    for k in range(1, len(ref)):
        target_vel = (ref[k] - ref[k - 1]) / dt
        gap = ref[k - 1] - pos
        toward = np.sign(gap) * np.minimum(np.abs(gap) / dt, _braking_speed(np.abs(gap), approach, dt))
        wish = target_vel + toward
        lo = np.maximum.reduce([-vmax, vel - amax * dt, -_braking_speed(pos - lower, amax, dt)])
        hi = np.minimum.reduce([vmax, vel + amax * dt, _braking_speed(upper - pos, amax, dt)])
        hi = np.maximum(hi, lo)  # rounding only; the bounds intersect by construction
        vel = np.clip(wish, lo, hi)
        pos = np.clip(pos + vel * dt, lower, upper)
        out[k] = pos
    return out


@dataclass(frozen=True)
class Violation:
    """Where a trajectory leaves one of its limits."""

    joint: str
    kind: str  # "position" | "velocity" | "acceleration"
    count: int  # samples outside the limit
    worst: float  # worst value, [rad], [rad/s] or [rad/s^2]
    limit: float  # the limit it broke (same unit)
    first_time: float  # [s] first sample outside

    def as_dict(self) -> dict:
        return {
            "joint": self.joint,
            "kind": self.kind,
            "count": self.count,
            "worst": round(self.worst, 6),
            "limit": round(self.limit, 6),
            "first_time_s": round(self.first_time, 4),
        }


def check_envelope(traj: np.ndarray, rate: float, limits: JointLimits, *, tol: float = REL_TOL) -> list[Violation]:
    """Every limit ``traj`` (N, J) breaks, judged by finite differences at ``rate``."""
    traj = np.asarray(traj, dtype=np.float64)
    found: list[Violation] = []
    span = limits.upper - limits.lower
    slack = tol * np.maximum(span, 1.0)
    below, above = traj < limits.lower - slack, traj > limits.upper + slack
    _collect(found, "position", below | above, np.where(below, traj, np.where(above, traj, 0.0)), limits, rate, 0)
    if len(traj) > 1:
        vel = np.diff(traj, axis=0) * rate
        bad = np.abs(vel) > limits.velocity * (1 + tol) + tol
        _collect(found, "velocity", bad, vel, limits, rate, 1)
    if len(traj) > 2:
        acc = np.diff(traj, n=2, axis=0) * rate * rate
        bad = np.abs(acc) > limits.acceleration * (1 + tol) + tol
        _collect(found, "acceleration", bad, acc, limits, rate, 1)
    return found


def _collect(found, kind, bad, values, limits, rate, offset) -> None:
    for j in np.flatnonzero(bad.any(axis=0)):
        rows = np.flatnonzero(bad[:, j])
        worst = values[rows, j][np.argmax(np.abs(values[rows, j]))]
        if kind == "position":
            limit = limits.lower[j] if worst < limits.lower[j] else limits.upper[j]
        else:
            limit = (limits.velocity if kind == "velocity" else limits.acceleration)[j]
        found.append(
            Violation(limits.names[j], kind, int(rows.size), float(worst), float(limit), (rows[0] + offset) / rate)
        )
