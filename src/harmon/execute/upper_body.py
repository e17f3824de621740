"""Joint targets on the control clock; the upper body (waist, head, arms, hands) is what the robot gets.

The motion's actuated joints are clipped into their limits, then resampled at the motion times of
the :class:`~harmon.execute.timeline.Timeline` with a PCHIP interpolant (piecewise cubic, shape
preserving: it never leaves the range of the samples it interpolates, so it cannot overshoot a
limit the samples respect). Mimic joints are recomputed from their sources afterwards.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import PchipInterpolator
from scipy.ndimage import gaussian_filter1d

from harmon.execute.safety import EnvelopeConfig, JointLimits
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion


@dataclass(frozen=True)
class JointTargets:
    """Joint position targets at the control rate."""

    rate: float  # [Hz]
    joint_names: tuple[str, ...]
    targets: np.ndarray  # (N, J) [rad]

    @property
    def times(self) -> np.ndarray:
        """(N,) [s] execution time of each row."""
        return np.arange(len(self.targets)) / self.rate

    def select(self, names: tuple[str, ...]) -> JointTargets:
        idx = [self.joint_names.index(n) for n in names]
        return JointTargets(self.rate, tuple(names), self.targets[:, idx])


def upper_body_joints(robot: RobotModel) -> tuple[str, ...]:
    """Waist, head, arm and hand joints (hand mimic joints included), in the robot's order."""
    fingers = set(robot.spec.hand_joints)
    actuated = {*robot.spec.upper_body_joints, *fingers}
    mimics = {r.joint for r in robot.mimic if r.source in fingers}
    wanted = actuated | mimics
    return tuple(n for n in robot.joint_names if n in wanted)


def _interpolant(motion: RobotMotion, limits: JointLimits) -> PchipInterpolator | None:
    cols = [motion.joint_index(n) for n in limits.names]
    values = np.clip(motion.joint_pos[:, cols], limits.lower, limits.upper)  # (T, A) [rad]
    if motion.num_frames < 2:
        return None
    return PchipInterpolator(np.arange(motion.num_frames) / motion.fps, values, axis=0, extrapolate=False)


def resample_joints(motion: RobotMotion, robot: RobotModel, limits: JointLimits, motion_time: np.ndarray) -> np.ndarray:
    """(N, A) [rad] the joints of ``limits`` (actuated), clipped and sampled at ``motion_time``."""
    interp = _interpolant(motion, limits)
    if interp is None:
        cols = [motion.joint_index(n) for n in limits.names]
        first = np.clip(motion.joint_pos[0, cols], limits.lower, limits.upper)
        return np.repeat(first[None], len(motion_time), axis=0)
    out = interp(np.clip(motion_time, 0.0, motion.duration))
    return np.clip(out, limits.lower, limits.upper)


def joint_slowdown(
    motion: RobotMotion, robot: RobotModel, limits: JointLimits, rate: float, config: EnvelopeConfig | None = None
) -> np.ndarray:
    """(M,) [-] slow-down the joints need on ``linspace(0, duration, M)`` (capped at ``max_slowdown``).

    Only the joints of ``config.time_scaled_groups`` count.
    Slowing by k divides velocities by k and accelerations by k^2.
    """
    config = config or EnvelopeConfig()
    scaled = set(robot.spec.joints_of(config.time_scaled_groups))
    limits = limits.subset(tuple(n for n in limits.names if n in scaled))
    interp = _interpolant(motion, limits)
    if interp is None or not limits.names:
        return np.ones(1)
    m = max(int(np.ceil(motion.duration * rate)) + 1, 2)
    s = np.linspace(0.0, motion.duration, m)
    vel = np.abs(interp.derivative(1)(s))  # (M, A) [rad/s]
    step = s[1] - s[0]
    smooth = gaussian_filter1d(interp(s), sigma=max(config.accel_smoothing_s / step, 1e-3), axis=0, mode="nearest")
    acc = np.abs(np.gradient(np.gradient(smooth, step, axis=0), step, axis=0))  # (M, A) [rad/s^2]
    need_v = np.max(vel / (config.speed_margin * limits.velocity), axis=1)
    need_a = np.sqrt(np.max(acc / (config.speed_margin * limits.acceleration), axis=1))
    need = np.nan_to_num(np.maximum(need_v, need_a), nan=1.0)
    return np.clip(need, 1.0, config.max_slowdown)


def expand_mimic(robot: RobotModel, actuated: np.ndarray, names: tuple[str, ...]) -> np.ndarray:
    """(N, J) every movable joint of ``robot`` from actuated values (N, A); others zero first."""
    full = np.zeros((len(actuated), len(robot.joint_names)))
    full[:, robot.indices(names)] = actuated
    return robot.apply_mimic(full)
