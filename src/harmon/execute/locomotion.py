"""Lower body -> walking commands: the pelvis path on the floor as body-frame velocities.

The robot's own walking controller (ZMP-based on the GR1) takes planar velocity commands
``(vx, vy, yaw_rate)`` in the pelvis heading frame: ``vx`` forward, ``vy`` to the robot's left
[m/s], ``yaw_rate`` counter-clockwise seen from above [rad/s]. From a robot motion:

1. the pelvis is projected on the floor: ``(x, y, yaw)``, yaw the heading of the pelvis x axis;
2. it is played on the shared :class:`~harmon.execute.timeline.Timeline` (slowed down where the
   path needs more speed or acceleration than the limits allow, instead of losing distance);
3. the played path is smoothed on the execution clock (Gaussians of ``smoothing_s`` for
   position and ``heading_smoothing_s`` for heading) to remove gait sway;
4. commands track that reference: feed-forward velocity plus a feedback on the gap between the
   reference and the pose reached by integrating the commands sent so far, clamped to the limits
   and to acceleration bounds;
5. stand / walk segments with hysteresis: the robot starts walking when the reference moves
   faster than the "on" thresholds or drifts more than ``drift_on`` from where the robot stands,
   and stops only after ``min_stand_s`` below the "off" thresholds. Commands are zero in stand.

Default limits (GR1-plausible, conservative for Fourier's stock walking controller):
``vx`` in [-0.5, 1.0] m/s, ``|vy|`` <= 0.4 m/s, ``|yaw_rate|`` <= 1.5 rad/s; accelerations
1.5 m/s^2 (x), 1.0 m/s^2 (y), 3.0 rad/s^2 (yaw).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.ndimage import gaussian_filter1d

from harmon.execute.timeline import Timeline
from harmon.geometry import quat_heading, world_to_heading
from harmon.types import RobotMotion


@dataclass(frozen=True)
class LocomotionLimits:
    vx_forward: float = 1.0  # [m/s]
    vx_backward: float = 0.5  # [m/s] magnitude
    vy: float = 0.4  # [m/s] magnitude, either side
    yaw_rate: float = 1.5  # [rad/s] magnitude
    ax: float = 1.5  # [m/s^2]
    ay: float = 1.0  # [m/s^2]
    yaw_accel: float = 3.0  # [rad/s^2]

    def as_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class LocomotionConfig:
    limits: LocomotionLimits = field(default_factory=LocomotionLimits)
    smoothing_s: float = 0.2  # [s] Gaussian sigma on the projected pelvis position (execution time)
    heading_smoothing_s: float = 0.12  # [s] Gaussian sigma on the heading (execution time)
    speed_margin: float = 0.9  # [-] share of the limits the feed-forward may use (rest: feedback)
    tracking_time_s: float = 0.5  # [s] time constant closing the gap to the reference
    walk_speed_on: float = 0.08  # [m/s]
    walk_speed_off: float = 0.04  # [m/s]
    yaw_rate_on: float = 0.15  # [rad/s]
    yaw_rate_off: float = 0.08  # [rad/s]
    drift_on: float = 0.08  # [m] gap that makes a standing robot step
    drift_off: float = 0.02  # [m]
    heading_drift_on: float = np.deg2rad(8.0)  # [rad]
    heading_drift_off: float = np.deg2rad(2.0)  # [rad]
    min_stand_s: float = 0.3  # [s] below the "off" thresholds before stopping


@dataclass(frozen=True)
class Segment:
    mode: str  # "stand" | "walk"
    start: float  # [s] execution time of the first tick
    end: float  # [s] execution time of the last tick

    def as_dict(self) -> dict:
        return {"mode": self.mode, "start": round(self.start, 4), "end": round(self.end, 4)}


@dataclass(frozen=True)
class LocomotionPlan:
    rate: float  # [Hz]
    commands: np.ndarray  # (N, 3) vx [m/s], vy [m/s], yaw_rate [rad/s]; row k holds over [t_k, t_k+1)
    walking: np.ndarray  # (N,) bool
    segments: tuple[Segment, ...]
    reference: np.ndarray  # (N, 3) smoothed pelvis path x, y [m], yaw [rad] at each tick
    target: np.ndarray  # (N, 3) raw projected pelvis path at each tick
    start: np.ndarray  # (3,) pose the integration starts from
    limits: LocomotionLimits

    def integrate(self) -> np.ndarray:
        """(N, 3) poses reached by integrating the commands from ``start``."""
        return integrate_commands(self.commands, self.rate, self.start)

    def path_error(self) -> tuple[float, float]:
        """Worst gap to the raw pelvis path: position [m], heading [deg]."""
        return path_error(self.integrate(), self.target)


def heading(quat_wxyz: np.ndarray) -> np.ndarray:
    """(T,) [rad] yaw of the body x axis projected on the floor, unwrapped."""
    return np.unwrap(quat_heading(quat_wxyz))


def floor_path(motion: RobotMotion) -> np.ndarray:
    """(T, 3) pelvis projected on the floor: x, y [m], heading [rad] unwrapped."""
    return np.column_stack([motion.root_pos[:, :2], heading(motion.root_quat)])


def smooth_pose_path(path: np.ndarray, rate: float, config: LocomotionConfig) -> np.ndarray:
    """(T, 3) planar path smoothed: position and heading each with their own width."""
    xy = smooth_path(path[:, :2], rate, config.smoothing_s)
    yaw = smooth_path(path[:, 2:], rate, config.heading_smoothing_s)
    return np.column_stack([xy, yaw])


def smooth_path(path: np.ndarray, fps: float, sigma_s: float) -> np.ndarray:
    """Gaussian-smoothed (T, C) path whose ends stay where the motion starts and ends.

    The path is extended by point reflection about its end points, so a motion that is already
    moving at its first or last frame is not pulled toward a standstill there.
    """
    sigma = sigma_s * fps
    if sigma <= 0 or len(path) < 3:
        return path.copy()
    pad = min(int(np.ceil(4 * sigma)), len(path) - 1)
    head = 2 * path[0] - path[1 : pad + 1][::-1]
    tail = 2 * path[-1] - path[-pad - 1 : -1][::-1]
    padded = np.concatenate([head, path, tail])
    return gaussian_filter1d(padded, sigma=sigma, axis=0, mode="nearest")[pad : pad + len(path)]


def required_slowdown(motion: RobotMotion, config: LocomotionConfig = LocomotionConfig()) -> np.ndarray:
    """(T,) [-] factor by which the smoothed pelvis path exceeds the limits at each frame."""
    if motion.num_frames < 2:
        return np.ones(motion.num_frames)
    ref = smooth_pose_path(floor_path(motion), motion.fps, config)
    vel = np.gradient(ref, 1.0 / motion.fps, axis=0)  # (T, 3)
    body = world_to_heading(vel[:, :2], ref[:, 2])
    lim = config.limits
    vx_lim = np.where(body[:, 0] >= 0, lim.vx_forward, lim.vx_backward)
    speed = np.column_stack(
        [np.abs(body[:, 0]) / vx_lim, np.abs(body[:, 1]) / lim.vy, np.abs(vel[:, 2]) / lim.yaw_rate]
    )
    # slowing down by k divides velocities by k and accelerations by k^2
    acc = np.gradient(np.column_stack([body, vel[:, 2]]), 1.0 / motion.fps, axis=0)
    accel = np.abs(acc) / np.array([lim.ax, lim.ay, lim.yaw_accel])
    return np.maximum(speed.max(axis=1), np.sqrt(accel.max(axis=1))) / config.speed_margin


def _sample(path: np.ndarray, fps: float, times: np.ndarray) -> np.ndarray:
    src = np.arange(len(path)) / fps
    return np.column_stack([np.interp(times, src, path[:, i]) for i in range(path.shape[1])])


def _clamp(u: np.ndarray, prev: np.ndarray, lim: LocomotionLimits, dt: float) -> np.ndarray:
    lo = np.array([-lim.vx_backward, -lim.vy, -lim.yaw_rate])
    hi = np.array([lim.vx_forward, lim.vy, lim.yaw_rate])
    step = np.array([lim.ax, lim.ay, lim.yaw_accel]) * dt
    return np.clip(np.clip(u, prev - step, prev + step), lo, hi)


def plan_locomotion(
    motion: RobotMotion, timeline: Timeline, config: LocomotionConfig = LocomotionConfig()
) -> LocomotionPlan:
    """Walking commands that make the robot follow the motion's pelvis path on ``timeline``."""
    raw = floor_path(motion)
    target = _sample(raw, motion.fps, timeline.motion_time)  # (N, 3)
    reference = smooth_pose_path(target, timeline.rate, config)  # smoothed on the execution clock
    n, dt = timeline.num_ticks, timeline.dt
    commands = np.zeros((n, 3))
    walking = np.zeros(n, dtype=bool)
    pose = reference[0].copy()
    start = pose.copy()
    gain = 1.0 / config.tracking_time_s
    moving, quiet = False, 0
    quiet_needed = max(int(round(config.min_stand_s / dt)), 1)
    prev = np.zeros(3)
    for k in range(n - 1):
        step = reference[k + 1] - reference[k]
        mid_yaw = pose[2] + 0.5 * step[2]
        ff = np.concatenate([world_to_heading(step[:2] / dt, mid_yaw), [step[2] / dt]])
        gap_xy = reference[k, :2] - pose[:2]
        gap = np.concatenate([world_to_heading(gap_xy, pose[2]), [reference[k, 2] - pose[2]]])
        speed, turn = np.hypot(*(step[:2] / dt)), abs(step[2] / dt)
        drift, drift_yaw = float(np.hypot(*gap_xy)), abs(gap[2])
        if not moving:
            moving = (
                speed > config.walk_speed_on
                or turn > config.yaw_rate_on
                or drift > config.drift_on
                or drift_yaw > config.heading_drift_on
            )
            quiet = 0
        else:
            calm = (
                speed < config.walk_speed_off
                and turn < config.yaw_rate_off
                and drift < config.drift_off
                and drift_yaw < config.heading_drift_off
            )
            quiet = quiet + 1 if calm else 0
            if quiet >= quiet_needed:
                moving = False
        u = ff + gain * gap if moving else np.zeros(3)
        u = _clamp(u, prev, config.limits, dt)
        commands[k], walking[k], prev = u, moving, u
        pose = _advance(pose, u, dt)
    walking[-1] = False
    return LocomotionPlan(
        rate=timeline.rate,
        commands=commands,
        walking=walking,
        segments=segments_of(walking, timeline.rate),
        reference=reference,
        target=target,
        start=start,
        limits=config.limits,
    )


def _advance(pose: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    mid_yaw = pose[2] + 0.5 * u[2] * dt
    c, s = np.cos(mid_yaw), np.sin(mid_yaw)
    return np.array([pose[0] + (c * u[0] - s * u[1]) * dt, pose[1] + (s * u[0] + c * u[1]) * dt, pose[2] + u[2] * dt])


def integrate_commands(commands: np.ndarray, rate: float, start: np.ndarray) -> np.ndarray:
    """(N, 3) poses from body-frame commands held over each control period (midpoint heading)."""
    dt = 1.0 / rate
    poses = np.empty((len(commands), 3))
    poses[0] = start
    for k in range(len(commands) - 1):
        poses[k + 1] = _advance(poses[k], commands[k], dt)
    return poses


def path_error(poses: np.ndarray, target: np.ndarray) -> tuple[float, float]:
    """Worst position gap [m] and heading gap [deg] between two (N, 3) planar paths."""
    pos = float(np.max(np.linalg.norm(poses[:, :2] - target[:, :2], axis=1))) if len(poses) else 0.0
    dyaw = np.angle(np.exp(1j * (poses[:, 2] - target[:, 2])))
    return pos, float(np.rad2deg(np.max(np.abs(dyaw)))) if len(poses) else 0.0


def segments_of(walking: np.ndarray, rate: float) -> tuple[Segment, ...]:
    """Contiguous runs of ``walking`` as stand / walk segments on the execution clock."""
    if len(walking) == 0:
        return ()
    edges = np.flatnonzero(np.diff(walking.astype(np.int8))) + 1
    starts = np.concatenate([[0], edges])
    ends = np.concatenate([edges, [len(walking)]])
    return tuple(
        Segment("walk" if walking[a] else "stand", a / rate, (b - 1) / rate) for a, b in zip(starts, ends, strict=True)
    )
