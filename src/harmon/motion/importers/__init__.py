"""Human-motion importers, one module per format, and :func:`load_motion` choosing among them.

Every importer returns a canonical :class:`~harmon.types.HumanMotion` (z up, metres, facing +x at
frame 0, pelvis over the origin, floor at z = 0) and raises a one-line
:class:`~harmon.errors.MotionFormatError` / :class:`~harmon.errors.InputError` on bad input.
"""

from __future__ import annotations

import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from harmon.errors import MotionFormatError, UnknownNameError
from harmon.motion.importers.common import existing_file, load_npy
from harmon.skeleton import NUM_JOINTS
from harmon.types import HumanMotion

FORMATS: dict[str, str] = {
    "bvh": "BVH motion capture (.bvh), joint names mapped by a preset or bvh_map",
    "humanml3d": "HumanML3D joint positions .npy (T, 22, 3), Y up, 20 fps",
    "hml263": "HumanML3D 263-dim features .npy (T, 263), 20 fps",
    "mdm": "MDM results.npy (pickled dict: motion (N, 22, 3, T), text, lengths)",
    "amass": "AMASS SMPL parameters .npz (poses, trans, betas, mocap_framerate); needs smpl_model",
}


def _bvh(path: Path, o: dict[str, Any]) -> HumanMotion:
    from harmon.motion.importers.bvh import load_bvh

    return load_bvh(path, bvh_map=o["bvh_map"], fps=o["fps"])


def _humanml3d(path: Path, o: dict[str, Any]) -> HumanMotion:
    from harmon.motion.importers.humanml3d import load_humanml3d

    return load_humanml3d(path, fps=o["fps"], array=o.get("array"))


def _hml263(path: Path, o: dict[str, Any]) -> HumanMotion:
    from harmon.motion.importers.hml263 import load_hml263

    return load_hml263(path, fps=o["fps"], array=o.get("array"))


def _mdm(path: Path, o: dict[str, Any]) -> HumanMotion:
    from harmon.motion.importers.mdm import load_mdm

    return load_mdm(path, sample=o["sample"], fps=o["fps"])


def _amass(path: Path, o: dict[str, Any]) -> HumanMotion:
    from harmon.motion.importers.amass import load_amass

    return load_amass(path, smpl_model=o["smpl_model"], fps=o["fps"])


_LOADERS: dict[str, Callable[[Path, dict[str, Any]], HumanMotion]] = {
    "bvh": _bvh,
    "humanml3d": _humanml3d,
    "hml263": _hml263,
    "mdm": _mdm,
    "amass": _amass,
}


def detect_format(path: Path | str) -> tuple[str, np.ndarray | None]:
    """The format of ``path`` by extension and content, and the array read to decide (if any)."""
    path = existing_file(path)
    suffix = path.suffix.lower()
    if suffix == ".bvh":
        return "bvh", None
    if suffix == ".npz":
        try:
            with np.load(path, allow_pickle=False) as npz:
                keys = list(npz.files)
        except (OSError, ValueError, EOFError, AttributeError, zipfile.BadZipFile) as exc:
            raise MotionFormatError(str(path), f"cannot be read as .npz ({exc})") from None
        if "poses" in keys:
            return "amass", None
        raise MotionFormatError(str(path), f"an .npz motion needs SMPL 'poses' (AMASS); has keys {keys}")
    if suffix == ".npy":
        try:
            array = load_npy(path)
        except MotionFormatError as exc:
            if "pickled" in exc.problem:
                return "mdm", None
            raise
        if array.ndim == 3 and array.shape[1:] == (NUM_JOINTS, 3):
            return "humanml3d", array
        if array.shape[-1:] == (263,) and (array.ndim == 2 or (array.ndim == 3 and array.shape[0] == 1)):
            return "hml263", array
        raise MotionFormatError(
            str(path),
            f"cannot tell the motion format of an array of shape {array.shape}: expected (T, 22, 3)"
            " HumanML3D joints or (T, 263) features (or pass format=...)",
        )
    raise MotionFormatError(
        str(path), f"unknown motion file extension {suffix or '(none)'!r}; use .bvh, .npy or .npz or pass format"
    )


def load_motion(
    path: Path | str,
    format: str = "auto",
    sample: int = 0,
    smpl_model: Path | str | None = None,
    bvh_map: Path | str | dict[str, Any] | None = None,
    fps: float | None = None,
) -> HumanMotion:
    """Import a human motion in any supported format as a canonical :class:`HumanMotion`.

    ``format``: ``"auto"`` or one of :data:`FORMATS`. ``sample``: which MDM sample. ``smpl_model``:
    SMPL model ``.npz`` (AMASS). ``bvh_map``: a preset name, JSON mapping file or dict (BVH).
    ``fps`` [Hz] overrides the file's frame rate (or the format's default, 20 for HumanML3D/MDM).
    """
    if format != "auto" and format not in _LOADERS:
        raise UnknownNameError("motion format", format, ["auto", *FORMATS])
    path = existing_file(path)
    options: dict[str, Any] = {"sample": sample, "smpl_model": smpl_model, "bvh_map": bvh_map, "fps": fps}
    if format == "auto":
        format, options["array"] = detect_format(path)
    return _LOADERS[format](path, options)


__all__ = ["FORMATS", "detect_format", "load_motion"]
