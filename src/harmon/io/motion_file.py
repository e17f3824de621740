"""``motion.npz``: the robot-motion contract other tools read.

Keys: ``fps`` (float), ``joint_names`` (J,) str, ``joint_pos`` (T, J) [rad], ``root_pos`` (T, 3) [m],
``root_quat`` (T, 4) wxyz, ``robot`` (the robot's name), ``text`` (str), ``source`` (str); and, in
the files Harmon writes, which robot model made the motion (:class:`RobotRecord`): ``robot_spec``
(the spec file of a user's robot, "" for a built-in one) and ``robot_hash`` (the model's content
hash, ``RobotModel.identity``). Files without these two keys (older ones, other tools') still load.
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from harmon.errors import InputError
from harmon.io.sniff import KINDS, sniff
from harmon.types import RobotMotion

KEYS = ("fps", "joint_names", "joint_pos", "root_pos", "root_quat", "robot", "text", "source")
RECORD_KEYS = ("robot_spec", "robot_hash")  # optional: the robot model a motion was made with
FILE_NAME = "motion.npz"
ZIP_TIME = (1980, 1, 1, 0, 0, 0)  # every member's time stamp: the same motion gives the same bytes


def write_npz(path: Path | str, **arrays: Any) -> Path:
    """An ``.npz`` like ``np.savez`` writes, without time stamps: equal arrays make equal files."""
    path = Path(path)
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_STORED) as archive:
        for key, value in arrays.items():
            info = zipfile.ZipInfo(f"{key}.npy", date_time=ZIP_TIME)
            info.external_attr = 0o644 << 16
            with archive.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, np.asanyarray(value), allow_pickle=False)
    return path


@dataclass(frozen=True)
class RobotRecord:
    """The robot model a saved motion was made with, beyond its name."""

    spec: str = ""  # the spec file of a user's robot (absolute path); "" for a built-in robot
    hash: str = ""  # ``RobotModel.identity`` (URDF and spec content); "" when not recorded


def save_robot_motion(motion: RobotMotion, path: Path | str, record: RobotRecord | None = None) -> Path:
    """``motion`` as ``path``; ``record`` (the model that made it) adds ``robot_spec`` and ``robot_hash``."""
    extra = {} if record is None else {"robot_spec": np.array(record.spec), "robot_hash": np.array(record.hash)}
    return write_npz(
        path,
        fps=np.float64(motion.fps),
        joint_names=np.array(motion.joint_names, dtype=str),
        joint_pos=motion.joint_pos.astype(np.float64),
        root_pos=motion.root_pos.astype(np.float64),
        root_quat=motion.root_quat.astype(np.float64),
        robot=np.array(motion.robot),
        text=np.array(motion.text),
        source=np.array(motion.source),
        **extra,
    )


def read_robot_record(path: Path | str) -> RobotRecord | None:
    """The robot record of a motion file, or None when it has none (a file of another tool)."""
    path = resolve_motion_path(path)
    try:
        with np.load(path, allow_pickle=False) as data:
            if not all(k in data.files for k in RECORD_KEYS):
                return None
            return RobotRecord(spec=str(data["robot_spec"]), hash=str(data["robot_hash"]))
    except (zipfile.BadZipFile, ValueError, OSError, EOFError) as exc:
        raise InputError(str(path), f"cannot read motion file ({exc})") from None


def resolve_motion_path(path: Path | str) -> Path:
    """A motion file, or a folder holding ``motion.npz``."""
    path = Path(path)
    if path.is_dir():
        path = path / FILE_NAME
    if not path.is_file():
        raise InputError(str(path), "no such motion file (expected motion.npz or a folder holding one)")
    return path


def load_robot_motion(path: Path | str) -> RobotMotion:
    path = resolve_motion_path(path)
    kind = sniff(path)
    if kind != "npz":
        hint = "; retarget it first: harmon retarget FILE --out DIR" if kind in ("bvh", "npy") else ""
        raise InputError(str(path), f"is {KINDS[kind]}, not a Harmon {FILE_NAME}{hint}")
    try:
        with np.load(path, allow_pickle=False) as data:
            missing = [k for k in KEYS if k not in data.files]
            if missing:
                raise InputError(str(path), f"not a Harmon motion file, missing keys {missing}")
            return RobotMotion(
                robot=str(data["robot"]),
                fps=float(data["fps"]),
                joint_names=tuple(str(n) for n in data["joint_names"]),
                joint_pos=data["joint_pos"],
                root_pos=data["root_pos"],
                root_quat=data["root_quat"],
                text=str(data["text"]),
                source=str(data["source"]),
            )
    except (zipfile.BadZipFile, ValueError, OSError, EOFError) as exc:
        raise InputError(str(path), f"cannot read motion file ({exc})") from None
