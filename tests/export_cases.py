"""Motions and checks shared by the export tests: a GR1 turning on a circle while waving, Harmon's own
forward kinematics (Pinocchio) of exported joint states, and quaternion checks."""

from __future__ import annotations

import numpy as np

from harmon.geometry import matrix_to_axis_angle, quat_to_matrix
from harmon.robots import load_robot
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion
from tests.robot_motions import make_motion, smoothstep, standing_joints

POS_TOL = 1e-5  # [m] body and root positions rebuilt by Harmon's forward kinematics
ROT_TOL = 1e-5  # [rad] body rotations rebuilt by Harmon's forward kinematics


def turning_wave(fps: float = 50.0, seconds: float = 2.0, turn: float = 1.5 * np.pi) -> RobotMotion:
    """A GR1 walking a quarter circle, turning by ``turn`` (past +-180 deg) and waving its right arm."""
    robot = load_robot("gr1t1")
    t = np.arange(int(round(seconds * fps)) + 1) / fps
    q = standing_joints(len(t))
    up = smoothstep(t, 0.0, 0.6)
    q[:, robot.index("right_shoulder_roll_joint")] = -1.3 * up
    q[:, robot.index("right_elbow_pitch_joint")] = -(1.0 + 0.5 * np.sin(2 * np.pi * 1.2 * t)) * up
    q[:, robot.index("waist_yaw_joint")] = 0.3 * np.sin(np.pi * t)
    arc = turn * smoothstep(t, 0.0, seconds)
    xy = np.column_stack([0.5 * np.sin(arc), 0.5 * (1 - np.cos(arc))])
    return make_motion(q, xy, arc, fps)


def flipped_signs(motion: RobotMotion) -> RobotMotion:
    """The same motion with its root quaternion negated on every other frame (the same rotations)."""
    quat = motion.root_quat.copy()
    quat[1::2] *= -1.0
    return RobotMotion(motion.robot, motion.fps, motion.joint_names, motion.joint_pos, motion.root_pos, quat)


def harmon_bodies(
    robot: RobotModel,
    root_pos: np.ndarray,
    root_quat: np.ndarray,
    joint_pos: np.ndarray,
    joint_names: tuple[str, ...] | list[str],
    bodies: tuple[str, ...] | list[str],
) -> tuple[np.ndarray, np.ndarray]:
    """(T, B, 3) positions and (T, B, 3, 3) rotations of links ``bodies`` by Harmon's (Pinocchio's)
    forward kinematics, from a root pose and joints ``joint_pos`` (T, J) named ``joint_names``."""
    q_robot = np.zeros((len(joint_pos), len(robot.joint_names)))
    q_robot[:, robot.indices(list(joint_names))] = joint_pos
    return robot.frame_placements(robot.to_q(root_pos, root_quat, q_robot), list(bodies))


def rotation_error(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(...,) [rad] angle between rotation matrices (..., 3, 3) (from the skew part: exact near zero)."""
    return np.linalg.norm(matrix_to_axis_angle(np.swapaxes(a, -1, -2) @ b), axis=-1)


def assert_bodies_match(robot, root_pos, root_quat, joint_pos, joint_names, bodies, body_pos, body_quat_wxyz):
    """The exported body poses equal Harmon's forward kinematics of the exported joint states."""
    pos, rot = harmon_bodies(robot, root_pos, root_quat, joint_pos, joint_names, bodies)
    assert np.abs(body_pos - pos).max() <= POS_TOL
    assert rotation_error(quat_to_matrix(body_quat_wxyz), rot).max() <= ROT_TOL


def assert_unit_and_continuous(quat: np.ndarray) -> None:
    """Quaternions (T, ..., 4): unit length and no sign flip between consecutive frames."""
    assert np.abs(np.linalg.norm(quat, axis=-1) - 1.0).max() < 1e-5
    assert (np.sum(quat[1:] * quat[:-1], axis=-1) > 0.0).all()


def fd(values: np.ndarray, fps: float) -> np.ndarray:
    """Central finite differences along time (one-sided at the ends)."""
    return np.gradient(np.asarray(values, dtype=np.float64), 1.0 / fps, axis=0)


def motion_folder(folder, motion: RobotMotion):
    """``folder/motion.npz`` holding ``motion``; returns the folder."""
    from pathlib import Path

    from harmon.io.motion_file import save_robot_motion

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    save_robot_motion(motion, folder / "motion.npz")
    return folder


def batch_output(folder, motions: dict[str, RobotMotion], failed: tuple[str, ...] = ()):
    """A batch output as ``harmon retarget DIR --out folder`` leaves it: one folder per motion below
    ``folder`` and ``index.jsonl`` (plus a failed input for each name in ``failed``)."""
    from pathlib import Path

    from harmon.batch.index import Index, Record

    folder = Path(folder)
    index = Index(folder)
    for name, motion in motions.items():
        motion_folder(folder / name, motion)
        index.append(Record(input=f"/data/{name}.bvh", output=name, status="done", sha256="0", options="0",
                            frames=motion.num_frames))  # fmt: skip
    for name in failed:
        index.append(Record(input=f"/data/{name}.bvh", output=name, status="failed", sha256="0", options="0",
                            error="the BVH skeleton has no hips"))  # fmt: skip
    return folder


def export(source, out, format: str, robot=None, **options):
    """``harmon.export.export_motions`` of ``source`` (a motion folder or a batch output) into ``out``."""
    from harmon.export import ExportConfig, export_inputs, export_motions

    config = ExportConfig(format=format, fps=options.pop("fps", None), source=options.pop("source", "motion"))
    return export_motions(export_inputs(source, config.source), robot or load_robot("gr1t1"), config, out, **options)
