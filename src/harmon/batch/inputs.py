"""The inputs of a batch: a folder (every motion file below it) or a glob, each with its output name."""

from __future__ import annotations

import glob
import hashlib
from pathlib import Path

from harmon.errors import InputError

MOTION_SUFFIXES = (".bvh", ".npy", ".npz")


def _fixed_prefix(pattern: str) -> Path:
    """The folder of a glob pattern before its first wildcard component."""
    parts = Path(pattern).parts
    fixed = []
    for part in parts:
        if any(c in part for c in "*?["):
            break
        fixed.append(part)
    return Path(*fixed) if fixed else Path(".")


def expand_inputs(spec: str | Path) -> tuple[Path, list[Path]]:
    """The root folder and the sorted motion files of a folder (searched recursively) or a glob."""
    spec = str(spec)
    path = Path(spec)
    if path.is_dir():
        root = path
        files = [p for p in path.rglob("*") if p.is_file() and p.suffix.lower() in MOTION_SUFFIXES]
    else:
        root = _fixed_prefix(spec)
        files = [Path(p) for p in glob.glob(spec, recursive=True) if Path(p).is_file()]
    if not files:
        raise InputError(spec, "no motion files (.bvh, .npy, .npz) found")
    return root, sorted(files)


def output_name(root: Path, path: Path) -> str:
    """The input's path below ``root`` without its suffix ("CMU/01/01_01_poses"): its output folder."""
    try:
        relative = path.resolve().relative_to(root.resolve())
    except ValueError:
        relative = Path(path.name)
    return relative.with_suffix("").as_posix()


def content_hash(path: Path) -> str:
    """SHA-256 of the file's bytes: an input whose content changed is retargeted again."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


__all__ = ["MOTION_SUFFIXES", "content_hash", "expand_inputs", "output_name"]
