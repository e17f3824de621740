"""Synthetic GR1 motions for the execution tests: standing, walking paths, turns, arm waves."""

from __future__ import annotations

import numpy as np

from harmon.robots import load_robot
from harmon.types import RobotMotion

STAND_KNEES = {"hip_pitch_joint": -0.26, "knee_pitch_joint": 0.52, "ankle_pitch_joint": -0.26}  # [rad]


def smoothstep(t: np.ndarray, t0: float, t1: float) -> np.ndarray:
    u = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return u * u * (3 - 2 * u)


def standing_joints(num_frames: int) -> np.ndarray:
    """(T, J) slightly bent legs, arms down, hands open."""
    robot = load_robot("gr1t1")
    q = np.zeros((num_frames, len(robot.joint_names)))
    for side in ("left", "right"):
        for joint, value in STAND_KNEES.items():
            q[:, robot.index(f"{side}_{joint}")] = value
    return q


def make_motion(
    joint_pos: np.ndarray,
    xy: np.ndarray | None = None,
    yaw: np.ndarray | None = None,
    fps: float = 30.0,
) -> RobotMotion:
    """A robot motion with soles on the floor, the pelvis following ``xy`` (T, 2) and heading ``yaw`` (T,)."""
    robot = load_robot("gr1t1")
    t = len(joint_pos)
    xy = np.zeros((t, 2)) if xy is None else xy
    yaw = np.zeros(t) if yaw is None else yaw
    quat = np.column_stack([np.cos(yaw / 2), np.zeros(t), np.zeros(t), np.sin(yaw / 2)])
    probe = robot.make_motion(fps, joint_pos, np.zeros((t, 3)), quat)
    feet, _ = robot.motion_frames(probe, list(robot.spec.foot_frames))
    height = robot.spec.sole_offset - feet[:, :, 2].min(axis=1)  # pelvis height that puts soles on z = 0
    return robot.make_motion(fps, joint_pos, np.column_stack([xy, height]), quat, text="synthetic")


def walk_distance(t: np.ndarray, speed: float, start: float = 0.3, ramp: float = 1.0) -> np.ndarray:
    """(T,) [m] distance walked at ``speed`` after a smooth start."""
    dt = t[1] - t[0]
    return speed * np.cumsum(smoothstep(t, start, start + ramp)) * dt


def straight_walk(speed: float = 0.8, seconds: float = 4.0, fps: float = 30.0, sway: float = 0.03) -> RobotMotion:
    """Walking forward (speed > 0) or backward, with a lateral pelvis sway of ``sway`` metres at 1 Hz."""
    t = np.arange(int(seconds * fps)) / fps
    d = walk_distance(t, speed)
    gait = smoothstep(t, 0.3, 1.3)
    xy = np.column_stack([d, sway * gait * np.sin(2 * np.pi * t)])
    return make_motion(standing_joints(len(t)), xy, 0.08 * gait * np.sin(2 * np.pi * t), fps)


def turn_in_place(angle: float = np.pi, seconds: float = 3.0, fps: float = 30.0) -> RobotMotion:
    t = np.arange(int(seconds * fps)) / fps
    return make_motion(standing_joints(len(t)), None, angle * smoothstep(t, 0.5, seconds - 0.8), fps)


def circle_walk(radius: float = 1.0, speed: float = 0.7, seconds: float = 8.0, fps: float = 30.0) -> RobotMotion:
    t = np.arange(int(seconds * fps)) / fps
    arc = walk_distance(t, speed) / radius
    xy = np.column_stack([radius * np.sin(arc), radius * (1 - np.cos(arc))])
    return make_motion(standing_joints(len(t)), xy, arc, fps)


def side_step(distance: float = 0.4, seconds: float = 3.0, fps: float = 30.0) -> RobotMotion:
    t = np.arange(int(seconds * fps)) / fps
    xy = np.column_stack([np.zeros_like(t), distance * smoothstep(t, 0.5, seconds - 0.5)])
    return make_motion(standing_joints(len(t)), xy, None, fps)


def wave(side: str = "right", seconds: float = 3.0, fps: float = 30.0, frequency: float = 1.2) -> RobotMotion:
    """Standing still, one arm raised to the side waving from the elbow."""
    robot = load_robot("gr1t1")
    t = np.arange(int(seconds * fps)) / fps
    q = standing_joints(len(t))
    up = smoothstep(t, 0.0, 0.8)
    sign = -1.0 if side == "right" else 1.0
    q[:, robot.index(f"{side}_shoulder_roll_joint")] = sign * 1.3 * up
    q[:, robot.index(f"{side}_shoulder_pitch_joint")] = -0.4 * up
    q[:, robot.index(f"{side}_elbow_pitch_joint")] = -(1.0 + 0.5 * np.sin(2 * np.pi * frequency * t)) * up
    return make_motion(q, fps=fps)


def forward_lean(degrees: float = 30.0, seconds: float = 2.0, fps: float = 30.0) -> RobotMotion:
    """The whole body leaning forward by ``degrees`` about the ankles, legs straight, soles flat."""
    robot = load_robot("gr1t1")
    n = int(seconds * fps)
    lean = np.deg2rad(degrees)
    q = np.zeros((n, len(robot.joint_names)))
    for side in ("left", "right"):  # the ankles bend back so that the soles stay flat
        q[:, robot.index(f"{side}_ankle_pitch_joint")] = -lean
    q = robot.clip(q)
    quat = np.tile([np.cos(lean / 2), 0.0, np.sin(lean / 2), 0.0], (n, 1))
    probe = robot.make_motion(fps, q, np.zeros((n, 3)), quat)
    feet, _ = robot.motion_frames(probe, list(robot.spec.foot_frames))
    root = np.column_stack([np.zeros((n, 2)), robot.spec.sole_offset - feet[:, :, 2].min(axis=1)])
    return robot.make_motion(fps, q, root, quat, text="lean forward")


def one_leg(seconds: float = 5.0, fps: float = 30.0, robot: str = "gr1t1") -> RobotMotion:
    """Standing on the right foot from 1.6 s to 3.4 s, the left knee raised; the pelvis stays centred
    (as generated one-leg stands do: their centre of mass off the standing sole)."""
    model = load_robot(robot)
    t = np.arange(int(seconds * fps)) / fps
    q = standing_joints(len(t))
    lift = smoothstep(t, 1.0, 1.6) - smoothstep(t, 3.4, 4.0)
    for joint, amount in (
        ("left_hip_pitch_joint", -0.5),
        ("left_knee_pitch_joint", 1.0),
        ("left_ankle_pitch_joint", -0.5),
    ):
        q[:, model.index(joint)] += amount * lift
    motion = make_motion(q, fps=fps)
    return RobotMotion(model.spec.name, fps, motion.joint_names, motion.joint_pos, motion.root_pos, motion.root_quat)
