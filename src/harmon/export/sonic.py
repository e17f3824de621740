"""``sonic``: reference motions for the SONIC deployment of GR00T whole-body control (the folder layout
its C++ ``MotionDataReader`` reads), one folder per clip.

Each ``OUT/<clip>/`` holds CSV files with a header row (the reader skips it; ours names the columns)
and one row per 50 Hz tick:

- ``joint_pos.csv``, ``joint_vel.csv`` (T, 29) [rad], [rad/s]: the Unitree G1's 29 body joints in
  **IsaacLab order** (breadth-first over the kinematic tree), the order the deployment expects;
- ``body_pos.csv`` (T, 3 B) [m], ``body_quat.csv`` (T, 4 B) **w x y z**, ``body_lin_vel.csv``,
  ``body_ang_vel.csv`` (T, 3 B) [m/s], [rad/s]: the 14 bodies SONIC tracks, world frame, the root
  (pelvis) first;
- ``metadata.txt``: ``Body part indexes:`` and the IsaacLab body index of each body column group.

SONIC drives the G1 only: a robot without those 29 joints cannot be described (finger joints of a
G1 with hands are left out), and the rate is fixed at 50 Hz.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from harmon.errors import FormatRobotError
from harmon.export.base import ClipFiles, Exporter, relative
from harmon.export.trajectory import Trajectory, build_trajectory
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

CONTRACT = json.loads((Path(__file__).with_name("sonic_g1.json")).read_text())  # the G1 as SONIC reads it
ISAACLAB_BODIES: tuple[str, ...] = tuple(CONTRACT["isaaclab_bodies"])  # the root and the 29 moving links
ISAACLAB_JOINTS: tuple[str, ...] = tuple(CONTRACT["isaaclab_joints"])  # the joint moving each body above
TRACKED_BODIES: tuple[str, ...] = tuple(CONTRACT["tracked_bodies"])  # SONIC's motion command's, the root first
RATE = 50.0  # [Hz] the deployment's control and playback rate


def _header(names: tuple[str, ...], axes: str) -> str:
    return ",".join(f"{n}_{a}" for n in names for a in axes)


def _save(path: Path, rows: np.ndarray, header: str) -> Path:
    np.savetxt(path, rows.reshape(len(rows), -1), delimiter=",", header=header, comments="", fmt="%.8f")
    return path


def metadata_text(name: str, frames: int) -> str:
    indexes = " ".join(str(ISAACLAB_BODIES.index(b)) for b in TRACKED_BODIES)
    return f"Metadata for: {name}\n{'=' * 30}\n\nBody part indexes:\n[{indexes}]\n\nTotal timesteps: {frames}\n"


def write_folder(traj: Trajectory, folder: Path, name: str) -> list[Path]:
    """The CSV files and ``metadata.txt`` of one clip in ``folder``."""
    cols = traj.joint_columns(ISAACLAB_JOINTS)
    rows = traj.body_rows(TRACKED_BODIES)
    files = [
        _save(folder / "joint_pos.csv", traj.joint_pos[:, cols], ",".join(ISAACLAB_JOINTS)),
        _save(folder / "joint_vel.csv", traj.joint_vel[:, cols], ",".join(ISAACLAB_JOINTS)),
        _save(folder / "body_pos.csv", traj.body_pos[:, rows], _header(TRACKED_BODIES, "xyz")),
        _save(folder / "body_quat.csv", traj.body_quat[:, rows], _header(TRACKED_BODIES, "wxyz")),
        _save(folder / "body_lin_vel.csv", traj.body_lin_vel[:, rows], _header(TRACKED_BODIES, "xyz")),
        _save(folder / "body_ang_vel.csv", traj.body_ang_vel[:, rows], _header(TRACKED_BODIES, "xyz")),
    ]
    meta = folder / "metadata.txt"
    meta.write_text(metadata_text(name, traj.num_frames))
    return [*files, meta]


class SonicExporter(Exporter):
    name: ClassVar[str] = "sonic"
    default_fps: ClassVar[float | None] = RATE
    fixed_fps: ClassVar[bool] = True

    def check(self, robot: RobotModel) -> None:
        from harmon.export.kinematics import kinematic_model

        missing = [j for j in ISAACLAB_JOINTS if j not in robot.joint_names]
        if missing:
            raise FormatRobotError(
                self.name,
                robot.spec.name,
                f"SONIC's deployment drives the Unitree G1's {len(ISAACLAB_JOINTS)} body joints; "
                f"this robot lacks {len(missing)} of them (e.g. {missing[0]!r})",
            )
        bodies = kinematic_model(robot).body_names
        absent = [b for b in TRACKED_BODIES if b not in bodies]
        if absent:
            raise FormatRobotError(self.name, robot.spec.name, f"SONIC tracks body {absent[0]!r}, which it lacks")

    def layout(self, robot: RobotModel) -> dict[str, Any]:
        from harmon.export.kinematics import BODY_FRAME

        return {
            "joint_names": list(ISAACLAB_JOINTS),
            "body_names": list(TRACKED_BODIES),
            "isaaclab_body_indexes": [ISAACLAB_BODIES.index(b) for b in TRACKED_BODIES],
            "dropped_joints": [j for j in robot.joint_names if j not in ISAACLAB_JOINTS],
            "quaternion": "wxyz",
            "frame": BODY_FRAME,
        }

    def write_clip(self, motion: RobotMotion, robot: RobotModel, fps: float, out: Path, name: str) -> ClipFiles:
        traj = build_trajectory(motion, robot, fps)
        folder = out / name
        folder.mkdir(parents=True)
        return ClipFiles(name, relative(write_folder(traj, folder, name), out), traj.num_frames, traj.fps)


SONIC = SonicExporter()

__all__ = ["ISAACLAB_BODIES", "ISAACLAB_JOINTS", "RATE", "SONIC", "TRACKED_BODIES", "SonicExporter", "metadata_text"]
