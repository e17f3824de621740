"""Choosing an importer: the formats, detecting a file's format, and :func:`load_motion`."""

from __future__ import annotations

import zipfile
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from harmon.errors import InputError, MotionFormatError, UnknownNameError
from harmon.motion.importers.common import ImportOptions, existing_file, load_npy, require_kind
from harmon.motion.importers.config import MAX_FPS, MIN_FPS
from harmon.registry import Registry
from harmon.skeleton import NUM_JOINTS
from harmon.types import HumanMotion

FORMATS: dict[str, str] = {
    "bvh": "BVH motion capture (.bvh), joint names mapped by a preset or bvh_map",
    "humanml3d": "HumanML3D joint positions .npy (T, 22, 3), Y up, 20 fps",
    "hml263": "HumanML3D 263-dim features .npy (T, 263), 20 fps",
    "mdm": "MDM results.npy (pickled dict: motion (N, 22, 3, T), text, lengths)",
    "amass": "AMASS SMPL parameters .npz (poses, trans, betas, mocap_framerate); needs smpl_model",
}


# format -> "module:read"; every entry is read(path, ImportOptions) -> HumanMotion
IMPORTERS: Registry[Callable[[Path, ImportOptions], HumanMotion]] = Registry(
    "motion format",
    {
        "bvh": "harmon.motion.importers.bvh:read",
        "humanml3d": "harmon.motion.importers.humanml3d:read",
        "hml263": "harmon.motion.importers.hml263:read",
        "mdm": "harmon.motion.importers.mdm:read",
        "amass": "harmon.motion.importers.amass:read",
    },
)
# the options each format uses; any other option given is refused
OPTIONS: dict[str, tuple[str, ...]] = {
    "bvh": ("bvh_map", "fps"),
    "humanml3d": ("fps",),
    "hml263": ("fps",),
    "mdm": ("sample", "fps"),
    "amass": ("smpl_model", "fps"),
}


def check_options(format: str, options: ImportOptions) -> None:
    """Refuse an option that ``format`` does not use (``--sample`` on a BVH, ...) or an fps out of range."""
    for name in options.given():
        if name not in OPTIONS[format]:
            users = [f for f, used in OPTIONS.items() if name in used]
            raise InputError(
                f"--{name.replace('_', '-')}", f"does not apply to {format} input (only to {', '.join(users)})"
            )
    if options.fps is not None and not (MIN_FPS <= options.fps <= MAX_FPS):
        raise InputError("--fps", f"must be between {MIN_FPS:g} and {MAX_FPS:g} Hz, got {options.fps:g}")


def detect_format(path: Path | str) -> tuple[str, np.ndarray | None]:
    """The format of ``path`` by extension and content, and the array read to decide (if any)."""
    path = existing_file(path)
    suffix = path.suffix.lower()
    if suffix == ".bvh":
        return "bvh", None
    if suffix == ".npz":
        require_kind(path, "npz", "an .npz archive")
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
    sample: int | None = None,
    smpl_model: Path | str | None = None,
    bvh_map: Path | str | dict[str, Any] | None = None,
    fps: float | None = None,
) -> HumanMotion:
    """Import a human motion in any supported format as a canonical :class:`HumanMotion`.

    ``format``: ``"auto"`` or one of :data:`FORMATS`. ``sample``: which MDM sample (default 0).
    ``smpl_model``: SMPL model ``.npz`` (AMASS). ``bvh_map``: a preset name, JSON mapping file or
    dict (BVH). ``fps`` [Hz] overrides the file's frame rate (or the format's default, 20 for
    HumanML3D/MDM). An option the format does not use is refused (:data:`OPTIONS`).
    """
    if format != "auto" and format not in IMPORTERS:
        raise UnknownNameError("motion format", format, ["auto", *FORMATS])
    path = existing_file(path)
    options = ImportOptions(sample=sample, smpl_model=smpl_model, bvh_map=bvh_map, fps=fps)
    array = None
    if format == "auto":
        format, array = detect_format(path)
    check_options(format, options)
    return IMPORTERS.load(format)(path, replace(options, array=array))


__all__ = ["FORMATS", "IMPORTERS", "OPTIONS", "check_options", "detect_format", "load_motion"]
