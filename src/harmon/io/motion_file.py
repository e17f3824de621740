"""``motion.npz``: the robot-motion contract other tools read.

Keys: ``fps`` (float), ``joint_names`` (J,) str, ``joint_pos`` (T, J) [rad], ``root_pos`` (T, 3) [m],
``root_quat`` (T, 4) wxyz, ``robot`` (registry name), ``text`` (str), ``source`` (str).
"""

from __future__ import annotations

import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from harmon.errors import InputError
from harmon.io.sniff import KINDS, sniff
from harmon.types import RobotMotion

KEYS = ("fps", "joint_names", "joint_pos", "root_pos", "root_quat", "robot", "text", "source")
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


def save_robot_motion(motion: RobotMotion, path: Path | str) -> Path:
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
    )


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
