"""HumanML3D 263-dim motion features -> joint positions (the RIC part), then the canonical frame.

Feature layout per frame (HumanML3D, 22 joints, Y up, 20 fps): ``[0]`` root angular velocity about Y
[rad/frame], ``[1:3]`` root XZ velocity in the heading frame [m/frame], ``[3]`` root height [m],
``[4:67]`` the 21 non-root joints relative to the root, heading-aligned [m], then rotations,
velocities and foot contacts (unused here).

Recovery follows HumanML3D's ``recover_from_ric``: the heading quaternion of frame t is
``(cos a_t, 0, sin a_t, 0)`` with ``a_t`` the sum of the yaw velocities of frames before t (so the
body turns by 2 a_t about Y); root velocities are rotated by its inverse and summed, and the local
joints are rotated by its inverse and shifted by the root's XZ position.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from harmon.errors import MotionFormatError
from harmon.geometry import quat_conjugate, quat_rotate
from harmon.motion.canonical import yup_to_zup
from harmon.motion.importers.common import ImportOptions, check_finite, check_fps, existing_file, finish, load_npy
from harmon.skeleton import NUM_JOINTS
from harmon.types import HumanMotion

FEATURE_DIM = 263
DEFAULT_FPS = 20.0  # [Hz] HumanML3D's frame rate
_RIC = slice(4, 4 + (NUM_JOINTS - 1) * 3)


def root_heading_and_position(features: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Heading quaternions (T, 4) wxyz and root positions (T, 3) [m, Y up] from (T, >=4) features."""
    yaw_velocity = features[:, 0]  # (T,) [rad/frame]
    angle = np.concatenate([[0.0], np.cumsum(yaw_velocity[:-1])])  # (T,)
    heading = np.zeros((len(features), 4))
    heading[:, 0] = np.cos(angle)
    heading[:, 2] = np.sin(angle)
    step = np.zeros((len(features), 3))  # (T, 3) root displacement into each frame, heading frame
    step[1:, [0, 2]] = features[:-1, 1:3]
    root = np.cumsum(quat_rotate(quat_conjugate(heading), step), axis=0)
    root[:, 1] = features[:, 3]
    return heading, root


def recover_from_ric(features: np.ndarray) -> np.ndarray:
    """(T, 22, 3) [m] joint positions in HumanML3D's own frame (Y up, floor y = 0, facing +Z)."""
    features = np.asarray(features, dtype=np.float64)
    heading, root = root_heading_and_position(features)
    local = features[:, _RIC].reshape(len(features), NUM_JOINTS - 1, 3)  # (T, 21, 3)
    inverse = np.broadcast_to(quat_conjugate(heading)[:, None, :], local.shape[:2] + (4,))
    joints = quat_rotate(inverse, local)
    joints[..., 0] += root[:, None, 0]
    joints[..., 2] += root[:, None, 2]
    return np.concatenate([root[:, None, :], joints], axis=1)


def load_hml263(
    path: Path | str,
    fps: float | None = None,
    mean: np.ndarray | None = None,
    std: np.ndarray | None = None,
    array: np.ndarray | None = None,
) -> HumanMotion:
    """A ``(T, 263)`` feature file as a canonical motion.

    ``mean``/``std`` (263,) undo a normalisation (``x * std + mean``) for features saved normalised.
    """
    source = str(path)
    if array is None:
        array = load_npy(existing_file(path))
    array = np.asarray(array)
    if array.ndim == 3 and array.shape[0] == 1:
        array = array[0]
    if array.ndim != 2 or array.shape[1] != FEATURE_DIM or array.shape[0] < 1:
        raise MotionFormatError(source, f"HumanML3D features must have shape (T, {FEATURE_DIM}), got {array.shape}")
    features = check_finite(array, source, "features")
    if std is not None:
        features = features * np.asarray(std, dtype=np.float64)
    if mean is not None:
        features = features + np.asarray(mean, dtype=np.float64)
    joints_yup = recover_from_ric(features)
    return finish(yup_to_zup(joints_yup), check_fps(fps, DEFAULT_FPS, source), source)


def read(path: Path, options: ImportOptions) -> HumanMotion:
    """The HumanML3D features entry of :data:`harmon.motion.importers.IMPORTERS`."""
    return load_hml263(path, fps=options.fps, array=options.array)
