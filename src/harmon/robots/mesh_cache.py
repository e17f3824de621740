"""Reduced render meshes kept on disk, so that a new process builds a render model in a fraction of a second.

Reducing the URDF's visual meshes to the render triangle budget takes about 1.5 s; the result
depends only on the mesh files and the reduction settings, so it is stored under the cache folder
(``HARMON_CACHE``, else ``$XDG_CACHE_HOME/harmon``, else ``~/.cache/harmon``; ``HARMON_CACHE=off``
turns it off), keyed by every mesh file's path, size and modification time and the settings.
Nothing is ever downloaded; a missing, unreadable or unwritable cache only costs the time.
"""

from __future__ import annotations

import hashlib
import logging
import os
import tempfile
from pathlib import Path

import numpy as np

log = logging.getLogger(__name__)

VERSION = 1  # bump when the reduction changes


def cache_dir() -> Path | None:
    """The cache folder, or None when caching is off."""
    env = os.environ.get("HARMON_CACHE", "").strip()
    if env.lower() in ("off", "0", "none", "false"):
        return None
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "harmon"


def mesh_key(files: list[str], settings: tuple) -> str:
    """Hex key of a set of mesh files (path, size, modification time) and reduction settings."""
    digest = hashlib.sha256(repr((VERSION, settings)).encode())
    for name in files:
        stat = os.stat(name)
        digest.update(f"{os.path.abspath(name)}|{stat.st_size}|{stat.st_mtime_ns}\n".encode())
    return digest.hexdigest()[:32]


def load_meshes(key: str, count: int) -> list[tuple[np.ndarray, np.ndarray]] | None:
    """The ``count`` stored (vertices, faces) of ``key``, or None."""
    folder = cache_dir()
    path = folder / f"meshes-{key}.npz" if folder else None
    if path is None or not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            meshes = [(data[f"v{k}"], data[f"f{k}"]) for k in range(count)]
    except (OSError, ValueError, KeyError) as exc:
        log.debug("mesh cache %s unreadable (%s); reducing again", path, exc)
        return None
    return meshes


def save_meshes(key: str, meshes: list[tuple[np.ndarray, np.ndarray]]) -> None:
    folder = cache_dir()
    if folder is None:
        return
    arrays = {f"v{k}": v for k, (v, _) in enumerate(meshes)} | {f"f{k}": f for k, (_, f) in enumerate(meshes)}
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".meshes-", suffix=".npz", dir=folder)
        with os.fdopen(fd, "wb") as out:
            np.savez(out, **arrays)  # type: ignore[arg-type]  # numpy's stubs type **kwds as allow_pickle
        os.replace(tmp, folder / f"meshes-{key}.npz")
    except OSError as exc:
        log.debug("mesh cache not written (%s)", exc)
