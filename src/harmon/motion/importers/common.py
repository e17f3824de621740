"""Checks and steps shared by the importers: loading arrays, validating them, finishing a motion."""

from __future__ import annotations

import logging
import pickle
import zipfile
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from harmon.errors import InputError, MotionFormatError
from harmon.io.sniff import KINDS, sniff
from harmon.motion.canonical import canonicalize
from harmon.skeleton import NUM_JOINTS
from harmon.types import HumanMotion, SmplParams

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class ImportOptions:
    """What an importer may be told besides the path (None: not given)."""

    sample: int | None = None  # which MDM sample (default 0)
    smpl_model: Path | str | None = None  # SMPL model .npz (AMASS)
    bvh_map: Path | str | dict[str, Any] | None = None  # preset name, JSON file or dict (BVH)
    fps: float | None = None  # [Hz] overrides the file's frame rate (or the format's default)
    array: np.ndarray | None = field(default=None, repr=False)  # the file's array, when already read

    def given(self) -> list[str]:
        """The names of the options that were given (``array`` aside)."""
        return [f.name for f in fields(self) if f.name != "array" and getattr(self, f.name) is not None]


def existing_file(path: Path | str, what: str = "motion file") -> Path:
    path = Path(path)
    if not path.is_file():
        raise InputError(str(path), f"no such {what}")
    return path


def require_kind(path: Path, kind: str, expected: str) -> None:
    """A :class:`MotionFormatError` naming what ``path`` is when it is not a file of ``kind``."""
    found = sniff(path)
    if found != kind:
        raise MotionFormatError(str(path), f"is {KINDS[found]}, not {expected}")


def load_npy(path: Path, allow_pickle: bool = False):
    """``np.load`` of a ``.npy`` file with every failure turned into a one-line :class:`MotionFormatError`.

    Only a file that begins like a ``.npy`` is read (``allow_pickle`` then allows its object arrays,
    never a bare pickle).
    """
    require_kind(path, "npy", "a NumPy .npy array")
    try:
        return np.load(path, allow_pickle=allow_pickle)
    except ValueError as exc:
        if not allow_pickle and "pickle" in str(exc).lower():
            raise MotionFormatError(str(path), "holds pickled objects, not a plain array") from None
        raise MotionFormatError(str(path), f"cannot be read as a .npy array ({exc})") from None
    except (OSError, EOFError, zipfile.BadZipFile, pickle.UnpicklingError, AttributeError, ImportError) as exc:
        raise MotionFormatError(str(path), f"cannot be read (truncated or not numpy: {exc})") from None


def check_finite(array: np.ndarray, source: str, what: str = "motion") -> np.ndarray:
    array = np.asarray(array, dtype=np.float64)
    if not np.all(np.isfinite(array)):
        bad = np.argwhere(~np.isfinite(array))
        raise MotionFormatError(
            source, f"{what} holds {len(bad)} NaN or infinite values (first at index {tuple(bad[0])})"
        )
    return array


def check_joints(array: np.ndarray, source: str) -> np.ndarray:
    """(T, 22, 3) finite float64 joints, or a clear error."""
    array = np.asarray(array)
    if array.ndim != 3 or array.shape[1:] != (NUM_JOINTS, 3) or array.shape[0] < 1:
        raise MotionFormatError(source, f"joint positions must have shape (T, {NUM_JOINTS}, 3), got {array.shape}")
    if not np.issubdtype(array.dtype, np.number):
        raise MotionFormatError(source, f"joint positions must be numbers, got dtype {array.dtype}")
    return check_finite(array, source, "joint positions")


def check_fps(fps: float | None, default: float | None, source: str) -> float:
    """``fps`` [Hz], else ``default`` (a file's rate, None when it has none), checked positive."""
    given = default if fps is None else fps
    if given is None:
        raise InputError(source, "has no frame rate; pass fps")
    try:
        value = float(given)
    except (TypeError, ValueError):
        raise InputError(source, f"fps must be a number, got {given!r}") from None
    if not (np.isfinite(value) and value > 0):
        raise InputError(source, f"fps must be positive, got {value}")
    return value


def finish(
    joints_zup: np.ndarray,
    fps: float,
    source: str,
    text: str = "",
    smpl: SmplParams | None = None,
) -> HumanMotion:
    """Canonicalise z-up joints [m] and wrap them as a :class:`HumanMotion`."""
    joints = canonicalize(check_finite(joints_zup, source, "joint positions"))
    height = float(np.ptp(joints[0, :, 2]))
    if not 0.3 < height < 3.0:
        log.warning("%s: body is %.2f m tall at frame 0; check the units", source, height)
    return HumanMotion(joints=joints, fps=fps, text=text, source=source, smpl=smpl)
