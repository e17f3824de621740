"""Typed values passed between Harmon's stages. Shapes are validated on construction.

Conventions everywhere: metres, radians, z up, quaternions wxyz.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from harmon.errors import InputError, ShapeError
from harmon.skeleton import NUM_JOINTS


def _check_finite(what: str, array: np.ndarray) -> None:
    if not np.all(np.isfinite(array)):
        bad = int(np.count_nonzero(~np.isfinite(array)))
        raise InputError(what, f"contains {bad} NaN or infinite values")


@dataclass(frozen=True)
class SmplParams:
    """SMPL parameters of a motion (AMASS layout), kept for tools that want them."""

    poses: np.ndarray  # (T, 3 * n_joints) [rad] axis-angle, SMPL frame
    trans: np.ndarray  # (T, 3) [m] root translation, SMPL frame
    betas: np.ndarray  # (B,) shape coefficients


@dataclass(frozen=True)
class HumanMotion:
    """Joint positions on the 22-joint SMPL skeleton.

    Canonical frame: z up, metres, facing +x at frame 0, floor at z = 0.
    """

    joints: np.ndarray  # (T, 22, 3) [m]
    fps: float  # [Hz]
    text: str = ""
    source: str = ""
    smpl: SmplParams | None = None

    def __post_init__(self) -> None:
        joints = np.asarray(self.joints, dtype=np.float64)
        if joints.ndim != 3 or joints.shape[1:] != (NUM_JOINTS, 3) or joints.shape[0] < 1:
            raise ShapeError("human joints", f"(T >= 1, {NUM_JOINTS}, 3)", tuple(joints.shape))
        _check_finite(self.source or "human motion", joints)
        if not (np.isfinite(self.fps) and self.fps > 0):
            raise InputError(self.source or "human motion", f"fps must be positive, got {self.fps}")
        object.__setattr__(self, "joints", joints)
        object.__setattr__(self, "fps", float(self.fps))

    @property
    def num_frames(self) -> int:
        return int(self.joints.shape[0])

    @property
    def duration(self) -> float:
        """[s] time from the first to the last frame."""
        return (self.num_frames - 1) / self.fps

    def with_joints(self, joints: np.ndarray) -> HumanMotion:
        return replace(self, joints=joints)


@dataclass(frozen=True)
class RobotMotion:
    """A whole-body robot trajectory: floating base plus every movable URDF joint.

    World frame z up; the robot faces +x at frame 0 with the pelvis over x = y = 0.
    """

    robot: str  # registry name, e.g. "gr1t1"
    fps: float  # [Hz]
    joint_names: tuple[str, ...]  # every movable URDF joint, mimic joints included
    joint_pos: np.ndarray  # (T, J) [rad]
    root_pos: np.ndarray  # (T, 3) [m]
    root_quat: np.ndarray  # (T, 4) wxyz
    text: str = ""
    source: str = ""

    def __post_init__(self) -> None:
        joint_pos = np.asarray(self.joint_pos, dtype=np.float64)
        root_pos = np.asarray(self.root_pos, dtype=np.float64)
        root_quat = np.asarray(self.root_quat, dtype=np.float64)
        n = len(self.joint_names)
        if joint_pos.ndim != 2 or joint_pos.shape[1] != n or joint_pos.shape[0] < 1:
            raise ShapeError("joint_pos", f"(T, {n})", tuple(joint_pos.shape))
        t = joint_pos.shape[0]
        if root_pos.shape != (t, 3):
            raise ShapeError("root_pos", f"({t}, 3)", tuple(root_pos.shape))
        if root_quat.shape != (t, 4):
            raise ShapeError("root_quat", f"({t}, 4)", tuple(root_quat.shape))
        for name, arr in (("joint_pos", joint_pos), ("root_pos", root_pos), ("root_quat", root_quat)):
            _check_finite(name, arr)
        norms = np.linalg.norm(root_quat, axis=1)
        if np.any(np.abs(norms - 1.0) > 1e-3):
            raise InputError("root_quat", "quaternions must be unit length (wxyz)")
        object.__setattr__(self, "joint_pos", joint_pos)
        object.__setattr__(self, "root_pos", root_pos)
        object.__setattr__(self, "root_quat", root_quat / norms[:, None])
        object.__setattr__(self, "joint_names", tuple(self.joint_names))
        object.__setattr__(self, "fps", float(self.fps))

    @property
    def num_frames(self) -> int:
        return int(self.joint_pos.shape[0])

    @property
    def duration(self) -> float:
        return (self.num_frames - 1) / self.fps

    def joint_index(self, name: str) -> int:
        from harmon.errors import UnknownNameError

        try:
            return self.joint_names.index(name)
        except ValueError:
            raise UnknownNameError("joint", name, self.joint_names) from None

    def column(self, name: str) -> np.ndarray:
        """(T,) [rad] trajectory of one joint."""
        return self.joint_pos[:, self.joint_index(name)]
