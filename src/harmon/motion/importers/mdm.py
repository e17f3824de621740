"""MDM ``results.npy`` (a pickled dict) -> one sample as a canonical :class:`HumanMotion`.

The dict holds ``motion`` (N, 22, 3, T) joint positions in HumanML3D's frame (Y up, metres, 20 fps),
``text`` (N prompts) and ``lengths`` (N valid frame counts). The file is a pickle: load only
results you trust.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from harmon.errors import InputError, MotionFormatError
from harmon.motion.canonical import yup_to_zup
from harmon.motion.importers.common import ImportOptions, check_fps, check_joints, existing_file, finish, load_npy
from harmon.skeleton import NUM_JOINTS
from harmon.types import HumanMotion

DEFAULT_FPS = 20.0  # [Hz] MDM's HumanML3D models


def read_results(path: Path | str) -> dict:
    """The results dict, checked for its keys."""
    source = str(path)
    data = load_npy(existing_file(path), allow_pickle=True)
    if isinstance(data, np.ndarray) and data.dtype == object and data.shape == ():
        data = data.item()
    if not isinstance(data, dict):
        raise MotionFormatError(source, "is not an MDM results file (expected a pickled dict)")
    missing = [k for k in ("motion", "text", "lengths") if k not in data]
    if missing:
        raise MotionFormatError(source, f"MDM results lack keys {missing} (has {sorted(map(str, data))})")
    return data


def load_mdm(path: Path | str, sample: int = 0, fps: float | None = None) -> HumanMotion:
    """Sample ``sample`` of an MDM results file, trimmed to its length, with its prompt as text."""
    source = str(path)
    data = read_results(path)
    motion = np.asarray(data["motion"])
    if motion.ndim != 4 or motion.shape[1:3] != (NUM_JOINTS, 3):
        raise MotionFormatError(source, f"MDM 'motion' must have shape (N, {NUM_JOINTS}, 3, T), got {motion.shape}")
    count = motion.shape[0]
    texts = list(np.asarray(data["text"], dtype=object).reshape(-1))
    lengths = np.asarray(data["lengths"]).reshape(-1)
    if len(texts) != count or len(lengths) != count:
        raise MotionFormatError(
            source, f"MDM results have {count} motions but {len(texts)} texts and {len(lengths)} lengths"
        )
    if not isinstance(sample, (int, np.integer)) or not 0 <= sample < count:
        raise InputError(source, f"sample must be in 0..{count - 1}, got {sample}")
    length = int(lengths[sample])
    if not 1 <= length <= motion.shape[3]:
        raise MotionFormatError(source, f"sample {sample} has length {length}, outside 1..{motion.shape[3]}")
    joints_yup = check_joints(np.moveaxis(motion[sample, :, :, :length], -1, 0), source)  # (T, 22, 3)
    fps = check_fps(fps, DEFAULT_FPS, source)
    return finish(yup_to_zup(joints_yup), fps, f"{source}#{sample}", text=str(texts[sample]))


def read(path: Path, options: ImportOptions) -> HumanMotion:
    """The MDM results entry of :data:`harmon.motion.importers.IMPORTERS`."""
    return load_mdm(path, sample=options.sample or 0, fps=options.fps)
