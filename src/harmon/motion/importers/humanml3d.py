"""HumanML3D joint positions ``(T, 22, 3)`` (Y up, metres, 20 fps) -> canonical :class:`HumanMotion`."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from harmon.motion.canonical import yup_to_zup
from harmon.motion.importers.common import ImportOptions, check_fps, check_joints, existing_file, finish, load_npy
from harmon.types import HumanMotion

DEFAULT_FPS = 20.0  # [Hz] HumanML3D's frame rate


def load_humanml3d(path: Path | str, fps: float | None = None, array: np.ndarray | None = None) -> HumanMotion:
    """A HumanML3D ``new_joints`` file (or an already loaded ``array`` from it) as a canonical motion."""
    source = str(path)
    if array is None:
        array = load_npy(existing_file(path))
    joints_yup = check_joints(array, source)  # (T, 22, 3) [m] Y up
    return finish(yup_to_zup(joints_yup), check_fps(fps, DEFAULT_FPS, source), source)


def read(path: Path, options: ImportOptions) -> HumanMotion:
    """The HumanML3D joints entry of :data:`harmon.motion.importers.IMPORTERS`."""
    return load_humanml3d(path, fps=options.fps, array=options.array)
