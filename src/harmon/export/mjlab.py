"""``mjlab``: the motion NPZ of mjlab's tracking task (``mjlab.tasks.tracking``), one file per clip.

Keys (float32 arrays, as mjlab's ``csv_to_npz`` writes them):

- ``fps`` (1,) [Hz];
- ``joint_pos``, ``joint_vel`` (T, J) [rad], [rad/s]: every hinge joint in MuJoCo's model order;
- ``body_pos_w`` (T, B, 3) [m], ``body_quat_w`` (T, B, 4) wxyz: body frames in the world;
- ``body_lin_vel_w``, ``body_ang_vel_w`` (T, B, 3) [m/s], [rad/s]: of each body frame's origin, world frame;
- ``joint_names`` (J,), ``body_names`` (B,): the orders above.

Bodies are those of the MuJoCo model compiled from the robot's URDF (links fixed to their parent
merged into it), root first, depth-first: mjlab indexes these arrays with its robot entity's body
indices, so the order must be the model's own. A dataset also gets ``packed/``, the layout of
mjlab's ``pack_motions`` script: one ``<key>.npy`` per array key above with the clips concatenated
along time, ``motion_ends.npy`` (cumulative frame counts), ``fps.npy``, ``joint_names.json`` and
``motion_names.json`` (and ``body_names.json``).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from harmon.export.base import ClipFiles, Exporter, relative
from harmon.export.trajectory import Trajectory, build_trajectory
from harmon.io.motion_file import write_npz
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

MOTION_FIELDS = ("joint_pos", "joint_vel", "body_pos_w", "body_quat_w", "body_lin_vel_w", "body_ang_vel_w")
PACKED_DIR = "packed"


def clip_arrays(traj: Trajectory) -> dict[str, np.ndarray]:
    """The NPZ content of one clip (see the module docstring)."""
    f32 = np.float32
    return {
        "fps": np.array([traj.fps], dtype=f32),
        "joint_pos": traj.joint_pos.astype(f32),
        "joint_vel": traj.joint_vel.astype(f32),
        "body_pos_w": traj.body_pos.astype(f32),
        "body_quat_w": traj.body_quat.astype(f32),
        "body_lin_vel_w": traj.body_lin_vel.astype(f32),
        "body_ang_vel_w": traj.body_ang_vel.astype(f32),
        "joint_names": np.array(traj.joint_names, dtype=str),
        "body_names": np.array(traj.body_names, dtype=str),
    }


class MjlabExporter(Exporter):
    name: ClassVar[str] = "mjlab"
    default_fps: ClassVar[float | None] = 50.0
    suffix: ClassVar[str] = ".npz"

    def layout(self, robot: RobotModel) -> dict[str, Any]:
        from harmon.export.kinematics import body_layout

        return body_layout(robot, "wxyz")

    def write_clip(self, motion: RobotMotion, robot: RobotModel, fps: float, out: Path, name: str) -> ClipFiles:
        traj = build_trajectory(motion, robot, fps)
        path = write_npz(out / f"{name}{self.suffix}", **clip_arrays(traj))
        return ClipFiles(name, relative([path], out), traj.num_frames, traj.fps)

    def write_extras(self, out: Path, clips: list[ClipFiles], robot: RobotModel, *, dataset: bool) -> tuple[str, ...]:
        """A dataset's ``packed/``: the clips concatenated as mjlab's packing script lays them out."""
        if not dataset or not clips:
            return ()
        packed = out / PACKED_DIR
        packed.mkdir()
        arrays: dict[str, list[np.ndarray]] = {key: [] for key in MOTION_FIELDS}
        lengths = []
        for clip in clips:
            with np.load(out / clip.files[0], allow_pickle=False) as data:
                for key in MOTION_FIELDS:
                    arrays[key].append(data[key])
                lengths.append(len(data["joint_pos"]))
                joint_names, body_names = data["joint_names"].tolist(), data["body_names"].tolist()
        written = [packed / f"{key}.npy" for key in MOTION_FIELDS]
        for key, path in zip(MOTION_FIELDS, written, strict=True):
            np.save(path, np.concatenate(arrays[key]))
        extra = {
            "motion_ends.npy": np.cumsum(lengths).astype(np.int64),
            "fps.npy": np.array([clips[0].fps], dtype=np.float64),
        }
        for file, value in extra.items():
            np.save(packed / file, value)
            written.append(packed / file)
        names = {
            "joint_names.json": joint_names,
            "motion_names.json": [c.name for c in clips],
            "body_names.json": body_names,
        }
        for file, value in names.items():
            (packed / file).write_text(json.dumps(value) + "\n")
            written.append(packed / file)
        return relative(written, out)


MJLAB = MjlabExporter()

__all__ = ["MJLAB", "MOTION_FIELDS", "PACKED_DIR", "MjlabExporter", "clip_arrays"]
