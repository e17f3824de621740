"""The canonical frame of a human motion: z up, metres, facing +x at frame 0, floor at z = 0.

Every importer ends with :func:`canonicalize`. The frame rate is never guessed here: it comes from
the file or from the caller.

Floor convention: z = 0 is the height of the lowest *foot joint* (ankles and feet/toes), taken
robustly over the motion (a low percentile of the per-frame minimum, so a few glitched frames do not
lift the whole motion). These are joint centres, not soles: on the SMPL / HumanML3D skeleton the foot
(toe-ball) joint sits about 2-4 cm above the real sole and the ankle about 6-9 cm above it, so in
the canonical frame the soles lie slightly below z = 0. This is the same convention HumanML3D uses
(its lowest joint rests on the floor); the retargeter places the robot's soles itself.
"""

from __future__ import annotations

import numpy as np

from harmon.geometry import rot_z
from harmon.skeleton import FOOT_JOINTS, INDEX, NUM_JOINTS

FLOOR_PERCENTILE = 2.0  # [%] of frames whose lowest foot joint may lie below the floor

# Proper rotation taking a Y-up frame to a Z-up one: (x, y, z) -> (x, -z, y), i.e. +90 deg about x.
YUP_TO_ZUP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def yup_to_zup(points: np.ndarray) -> np.ndarray:
    """(..., 3) points of a Y-up frame expressed in the Z-up frame (a rotation, never a mirror)."""
    return np.asarray(points, dtype=np.float64) @ YUP_TO_ZUP.T


def zup_to_yup(points: np.ndarray) -> np.ndarray:
    """Inverse of :func:`yup_to_zup`."""
    return np.asarray(points, dtype=np.float64) @ YUP_TO_ZUP


def up_axis_rotation(up: str) -> np.ndarray:
    """(3, 3) rotation taking a frame whose up axis is ``up`` (``"x"``, ``"-y"``, ...) to Z up."""
    from harmon.errors import UnknownNameError

    table = {
        "z": np.eye(3),
        "-z": np.diag([1.0, -1.0, -1.0]),
        "y": YUP_TO_ZUP,
        "-y": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]),
        "x": np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]),
        "-x": np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]),
    }
    key = up.strip().lower().lstrip("+")
    if key not in table:
        raise UnknownNameError("up axis", up, ["x", "y", "z", "-x", "-y", "-z"])
    return table[key]


def detect_up_axis(joints: np.ndarray) -> str | None:
    """The up axis (``"y"``, ``"-z"``, ...) of (T, 22, 3) joints in some frame: where the head sits
    above the ankles (median over frames). None when the body is upright along no axis."""
    joints = np.asarray(joints, dtype=np.float64)
    ankles = 0.5 * (joints[:, INDEX["l_ankle"]] + joints[:, INDEX["r_ankle"]])
    rise = np.median(joints[:, INDEX["head"]] - ankles, axis=0)  # (3,)
    axis = int(np.argmax(np.abs(rise)))
    if abs(rise[axis]) < 0.6 * np.linalg.norm(rise):
        return None
    return ("" if rise[axis] > 0 else "-") + "xyz"[axis]


def facing_yaw(joints: np.ndarray) -> np.ndarray:
    """(T,) [rad] heading of the body about z per frame; 0 when facing +x.

    The body's left is the mean of the hip and shoulder across vectors (right -> left); forward is
    ``left x up``, so a body whose left points to +y faces +x.
    """
    joints = np.asarray(joints, dtype=np.float64)
    across = (joints[:, INDEX["l_hip"]] - joints[:, INDEX["r_hip"]]) + (
        joints[:, INDEX["l_shoulder"]] - joints[:, INDEX["r_shoulder"]]
    )  # (T, 3)
    forward = np.cross(across, np.array([0.0, 0.0, 1.0]))  # (T, 3)
    return np.arctan2(forward[:, 1], forward[:, 0])


def floor_height(joints: np.ndarray) -> float:
    """[m] robust height of the lowest foot joint over the motion (see the module note)."""
    lowest = np.asarray(joints)[:, list(FOOT_JOINTS), 2].min(axis=1)  # (T,)
    return float(np.percentile(lowest, FLOOR_PERCENTILE))


def canonical_transform(joints: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rotation (3, 3) and offset (3,) [m] with ``canonical = joints @ R.T + offset``."""
    joints = np.asarray(joints, dtype=np.float64)
    if joints.ndim != 3 or joints.shape[1:] != (NUM_JOINTS, 3) or joints.shape[0] < 1:
        from harmon.errors import ShapeError

        raise ShapeError("joints", f"(T, {NUM_JOINTS}, 3)", tuple(joints.shape))
    rot = rot_z(-float(facing_yaw(joints[:1])[0]))
    pelvis0 = rot @ joints[0, INDEX["pelvis"]]
    floor = floor_height(joints @ rot.T)
    offset = np.array([-pelvis0[0], -pelvis0[1], -floor])
    return rot, offset


def canonicalize(joints: np.ndarray) -> np.ndarray:
    """(T, 22, 3) [m] z-up joints moved to the canonical frame.

    Pelvis over x = y = 0 at frame 0, facing +x at frame 0 (rotation about z only), floor at z = 0.
    """
    rot, offset = canonical_transform(joints)
    return np.asarray(joints, dtype=np.float64) @ rot.T + offset
