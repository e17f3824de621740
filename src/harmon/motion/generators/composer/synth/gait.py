"""Stepping: footsteps that follow the root path, and the body's rhythm while stepping.

Each foot lands where the root will be at its mid-stance (plus half the step width) and stays
there until it lifts again, so feet never slide. The landing times drive the pelvis bob and sway,
the pelvis and chest counter-rotation and the arm swing (each arm swings with the opposite leg).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np

from harmon.motion.generators.composer.synth.arm_poses import arm_pose, swing_arm
from harmon.motion.generators.composer.synth.buffer import LEFT, RIGHT, PoseBuffer
from harmon.motion.generators.composer.synth.feet import FootMove
from harmon.motion.generators.composer.synth.timing import cosine_series, envelope, slerp

TOE_OUT = np.deg2rad(4.0)  # [rad] feet point slightly outward
TURN_WIDTH = 0.14  # [m] half the ankles' spread turning on the spot: wider than walking, so the thighs stay clear as the hips turn
PLANT_AT = 0.42  # a foot lands where the root will be this far into its stance (the rear leg extends by toe-off)


@dataclass(frozen=True)
class Gait:
    """How a person steps in one style of locomotion."""

    name: str
    speed: float  # [m/s] nominal ground speed
    step_time: float  # [s] per step at nominal speed
    swing: float  # fraction of a stride (two steps) one foot is in the air
    lift: float  # [m] ankle clearance at mid-swing
    width: float  # [m] half the lateral distance between the ankles
    heel_rise: float  # [deg] toe-off pitch
    bob: float  # [m] pelvis rise at mid-stance (negative: lowest at mid-stance, as in running)
    sway: float  # [m] pelvis shift toward the stance foot
    arm_swing: float  # [deg] shoulder swing amplitude
    pelvis_turn: float  # [deg] pelvis rotation toward the swinging leg
    lean: float  # [deg] trunk forward lean
    crouch: float  # [m] pelvis lowered while moving
    ramp: float  # [s] speed ramp at start and stop
    run_arms: float = 0.0  # 0..1 elbows bent as in running


GAITS: dict[str, Gait] = {
    g.name: g
    for g in (
        Gait("walk", 1.1, 0.5, 0.40, 0.09, 0.085, 20, 0.016, 0.022, 18, 5, 2, 0.0, 0.7),
        Gait("jog", 2.1, 0.37, 0.60, 0.14, 0.06, 35, -0.025, 0.012, 32, 6, 6, 0.035, 0.6, 0.8),
        Gait("run", 3.0, 0.33, 0.64, 0.18, 0.055, 40, -0.035, 0.01, 40, 7, 9, 0.05, 0.8, 1.0),
        Gait("back", 0.65, 0.6, 0.40, 0.07, 0.09, 0, 0.01, 0.02, 9, 3, -1, 0.01, 0.6),
        Gait("side", 0.45, 0.55, 0.42, 0.06, 0.11, 0, 0.008, 0.0, 3, 0, 0, 0.02, 0.5),
        Gait("turn", 0.0, 0.48, 0.42, 0.055, TURN_WIDTH, 0, 0.006, 0.01, 3, 0, 0, 0.015, 0.4),
        Gait("sneak", 0.6, 0.7, 0.36, 0.07, 0.09, 10, 0.008, 0.015, 8, 3, 12, 0.08, 0.8),
        Gait("march", 1.0, 0.55, 0.42, 0.22, 0.09, 15, 0.012, 0.02, 30, 4, 0, 0.0, 0.6),
        Gait("climb", 0.6, 0.65, 0.42, 0.24, 0.09, 10, 0.012, 0.02, 12, 3, 8, 0.02, 0.7),
        Gait("recover", 0.9, 0.3, 0.45, 0.07, 0.1, 10, 0.0, 0.01, 0, 0, 0, 0.04, 0.25),
    )
}


@dataclass
class StepWindow:
    """The steps taken during one locomotion action."""

    t0: float  # [s]
    t1: float  # [s] root stops
    gait: Gait
    tempo: float  # speed factor
    landings: list[tuple[float, int]] = field(default_factory=list)  # (time [s], foot)

    @property
    def end(self) -> float:
        return max([self.t1] + [t for t, _ in self.landings])


def step_time(gait: Gait, tempo: float) -> float:
    """[s] one step at a speed factor ``tempo`` (cadence rises with speed)."""
    return gait.step_time / max(tempo, 0.3) ** 0.45


def home(buf: PoseBuffer, foot: int, time: float, width: float) -> tuple[np.ndarray, float]:
    """Ankle position and heading a foot takes under the root pose at ``time``."""
    sign = 1.0 if foot == LEFT else -1.0
    pos = buf.heading_to_world(time, np.array([0.0, sign * width, buf.body.ankle_height]))
    _, yaw = buf.root_at(time)
    return pos, yaw + sign * TOE_OUT


def take_steps(buf: PoseBuffer, window: StepWindow, lead: int, closing: bool) -> None:
    """Plan the footsteps of ``window`` on the root path already written in ``buf``."""
    gait, tempo = window.gait, window.tempo
    t_step = step_time(gait, tempo)
    t_swing = gait.swing * 2.0 * t_step
    stance = 2.0 * t_step - t_swing
    foot = lead
    t_lift = max(window.t0 + 0.04, buf.feet[foot].free_from() + 0.05)
    extra = 0
    for _ in range(600):
        moving = t_lift < window.t1 - 0.05
        target, yaw = home(buf, foot, min(t_lift + t_swing + PLANT_AT * stance, window.t1), gait.width)
        cur, cur_yaw = buf.feet[foot].placement(t_lift)
        needed = np.linalg.norm(target[:2] - cur[:2]) > 0.03 or abs(_wrap(yaw - cur_yaw)) > np.deg2rad(6)
        if not moving:
            if not closing or extra >= 2:
                break
            extra += 1
        if needed or (moving and gait.speed > 0):
            forward = np.dot(target[:2] - cur[:2], [np.cos(cur_yaw), np.sin(cur_yaw)])
            rise = np.deg2rad(gait.heel_rise) if forward > 0.2 else 0.0
            move = FootMove(
                t0=t_lift,
                t1=t_lift + t_swing,
                start=cur,
                end=target,
                yaw0=cur_yaw,
                yaw1=cur_yaw + _wrap(yaw - cur_yaw),
                lift=gait.lift * (0.6 if not moving else 1.0),
                heel_rise=rise,
                heel_time=0.35 * stance if rise else 0.0,
            )
            if buf.feet[foot].add(move):
                window.landings.append((move.t1, foot))
        t_lift += t_step
        foot = 1 - foot


def apply_rhythm(buf: PoseBuffer, windows: list[StepWindow], rng: np.random.Generator) -> None:
    """Bob, sway, counter-rotation, lean and arm swing from all step windows (in place)."""
    if not windows:
        return
    t = buf.t
    landings = sorted((time, foot) for w in windows for time, foot in w.landings)
    if landings:
        times = [time for time, _ in landings]
        phase = cosine_series(t, times, [1.0 if foot == RIGHT else -1.0 for _, foot in landings])
    else:
        phase = np.zeros_like(t)
    amp = 1.0 + 0.08 * rng.standard_normal()
    for w in windows:
        g = w.gait
        level = envelope(t, w.t0, w.end + 0.15, min(g.ramp, 0.5), 0.4) * min(w.tempo, 1.4)
        bob = _bob(t, w, buf)
        buf.pelvis_dz += level * (abs(g.bob) * bob - g.crouch)
        buf.pelvis_shift[:, 1] -= level * g.sway * _delayed(t, phase, 0.12)
        buf.pelvis_ang[:, 2] += level * np.deg2rad(g.pelvis_turn) * phase
        buf.spine[:, 2] -= level * np.deg2rad(1.6 * g.pelvis_turn) * phase
        buf.spine[:, 1] += level * np.deg2rad(g.lean)
        swing = level * np.deg2rad(g.arm_swing) * amp * phase
        if g.run_arms > 0:
            for side in (LEFT, RIGHT):
                u, f = arm_pose("run", side)
                wgt = g.run_arms * np.clip(level, 0, 1)
                buf.arm_upper[side] = slerp(buf.arm_upper[side], u, wgt)
                buf.arm_lower[side] = slerp(buf.arm_lower[side], f, wgt)
        swing_arm(buf, LEFT, swing)
        swing_arm(buf, RIGHT, -swing)


def _bob(t: np.ndarray, w: StepWindow, buf: PoseBuffer) -> np.ndarray:
    """(T,) walking: +1 at mid-stance, -1 at each landing (inverted pendulum); running: the reverse."""
    times = sorted(time for time, _ in w.landings)
    if len(times) < 2:
        return np.zeros_like(t)
    lag = 0.18 if w.gait.bob < 0 else 0.0  # running: lowest just after landing, highest in flight
    out = np.zeros_like(t)
    for a, b in itertools.pairwise(times):
        sel = (t >= a) & (t < b)
        out[sel] = -np.cos(2 * np.pi * ((t[sel] - a) / max(b - a, 1e-3) - lag))
    return out


def _delayed(t: np.ndarray, phase: np.ndarray, delay: float) -> np.ndarray:
    return np.interp(t - delay, t, phase)


def _wrap(a: float) -> float:
    return float((a + np.pi) % (2 * np.pi) - np.pi)
