"""Convex hulls of the URDF's collision meshes, kept on disk.

Self-collision checks use each collision mesh's convex hull (GJK on hulls instead of triangle-soup
tests). Parsing the full meshes to build those hulls takes about a second per process (the GR1's
collision meshes hold 314k triangles); a hull has a few hundred. So each STL collision mesh's hull
is computed once and stored as a small binary STL in the cache folder
(``harmon.robots.mesh_cache.cache_dir``, keyed by the mesh file's path, size and modification
time), and the collision model is built from a URDF text that names the hulls instead. The convex
hull of a hull is the hull itself, so the checks are unchanged. Other mesh formats, and any cache
problem, leave the mesh as it is (it only costs the time).
"""

from __future__ import annotations

import hashlib
import logging
import os
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from harmon.robots.mesh_cache import cache_dir

log = logging.getLogger(__name__)

VERSION = 1  # bump when the hull files change


def read_stl(path: Path) -> np.ndarray:
    """(3 K, 3) triangle corners of a binary or ASCII STL file."""
    data = Path(path).read_bytes()
    if len(data) >= 84:
        count = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
        if 84 + 50 * count == len(data):
            record = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attr", "<u2")])
            return np.frombuffer(data, dtype=record, count=count, offset=84)["corners"].reshape(-1, 3)
    words = data.decode("ascii", errors="replace").split()
    rows = [words[k + 1 : k + 4] for k, w in enumerate(words) if w == "vertex"]
    return np.asarray(rows, dtype=np.float64).reshape(-1, 3)


def write_stl(path: Path, vertices: np.ndarray, faces: np.ndarray) -> None:
    """A binary STL of triangles ``faces`` (F, 3) indexing ``vertices`` (V, 3)."""
    record = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attr", "<u2")])
    out = np.zeros(len(faces), dtype=record)
    corners = vertices[faces]  # (F, 3, 3)
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    out["normal"] = normal / np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
    out["corners"] = corners
    with open(path, "wb") as fh:
        fh.write(b"harmon convex hull".ljust(80, b" "))
        fh.write(np.uint32(len(faces)).tobytes())
        fh.write(out.tobytes())


def hull_file(mesh: Path, folder: Path) -> Path | None:
    """The cached hull STL of ``mesh`` (made now if missing), or None when it cannot be made."""
    try:
        stat = mesh.stat()
        key = hashlib.sha256(f"{VERSION}|{mesh.resolve()}|{stat.st_size}|{stat.st_mtime_ns}".encode()).hexdigest()
        path = folder / f"hull-{key[:32]}.stl"
        if path.is_file():
            return path
        from scipy.spatial import ConvexHull, QhullError

        points = np.unique(read_stl(mesh), axis=0)
        try:
            hull = ConvexHull(points)
        except (QhullError, ValueError):  # flat or degenerate: keep the mesh itself
            return None
        used, faces = np.unique(hull.simplices, return_inverse=True)
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".hull-", suffix=".stl", dir=folder)
        os.close(fd)
        write_stl(Path(tmp), points[used], faces.reshape(-1, 3))
        os.replace(tmp, path)
        return path
    except OSError as exc:
        log.debug("collision hull of %s not cached (%s)", mesh, exc)
        return None


def with_hulls(urdf_text: str) -> str:
    """``urdf_text`` (mesh paths absolute) with every STL collision mesh replaced by its cached hull."""
    folder = cache_dir()
    if folder is None:
        return urdf_text
    root = ET.fromstring(urdf_text)
    changed = False
    for collision in root.iter("collision"):
        for mesh in collision.iter("mesh"):
            name = Path(mesh.attrib.get("filename", ""))
            if name.suffix.lower() != ".stl" or not name.is_absolute() or not name.is_file():
                continue
            hull = hull_file(name, folder / "hulls")
            if hull is not None:
                mesh.set("filename", str(hull))
                changed = True
    return ET.tostring(root, encoding="unicode") if changed else urdf_text


__all__ = ["hull_file", "read_stl", "with_hulls", "write_stl"]
