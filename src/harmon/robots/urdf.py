"""Locating a robot's URDF, preparing it for the loaders, and reading what Pinocchio does not keep.

Preparation (:func:`prepared_urdf`) turns a URDF as vendors ship it into one every loader reads the
same way: a leading ``world`` link with a ``floating`` (or ``fixed``) joint to the robot is dropped
(Harmon adds its own free-flyer root), and every mesh path becomes absolute: relative paths are
relative to the URDF's folder, ``package://NAME/rest`` is looked up in the spec's package folders
and then in the URDF's parent folders (a folder named NAME, or holding one), ``file://`` is a path.
"""

from __future__ import annotations

import hashlib
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from harmon.errors import MissingDependencyError
from harmon.robots.spec import RobotSpec, SpecError

PACKAGE = "package://"


@dataclass(frozen=True)
class MimicRule:
    """``joint = multiplier * source + offset``, as in the URDF ``<mimic>`` tag."""

    joint: str
    source: str
    multiplier: float
    offset: float  # [rad]


def fourier_urdf(description: str) -> Path:
    """Path of a URDF shipped by ``fourier-robot-descriptions``."""
    try:
        from fourier_robot_descriptions.fourier import PACKAGE_PATH
    except ImportError as exc:  # pragma: no cover - a hard dependency
        raise MissingDependencyError("the robot model", "pip install fourier-robot-descriptions") from exc
    path = Path(PACKAGE_PATH) / f"{description}.urdf"
    if not path.is_file():
        raise MissingDependencyError(f"robot description {description!r}", f"the file {path}")
    return path


def urdf_path(spec: RobotSpec) -> Path:
    """The URDF file of ``spec``: its ``description`` in fourier-robot-descriptions, or its ``urdf``
    path relative to the spec file."""
    if spec.description is not None:
        return fourier_urdf(spec.description)
    assert spec.urdf is not None  # the spec validator requires one of the two
    base = spec.spec_file.parent if spec.spec_file is not None else Path.cwd()
    path = (base / spec.urdf).expanduser().resolve()
    if not path.is_file():
        raise SpecError(spec.label, "urdf", f"no URDF file at {path}")
    return path


def package_dirs(spec: RobotSpec) -> tuple[Path, ...]:
    base = spec.spec_file.parent if spec.spec_file is not None else Path.cwd()
    return tuple((base / p).resolve() for p in spec.package_dirs)


@lru_cache(maxsize=64)
def _content(path: Path, mtime_ns: int, size: int) -> bytes:
    return path.read_bytes()


def urdf_bytes(path: Path) -> bytes:
    """The file's bytes (cached while its modification time and size stay the same)."""
    stat = path.stat()
    return _content(path, stat.st_mtime_ns, stat.st_size)


def content_hash(*parts: bytes) -> str:
    digest = hashlib.sha256()
    for part in parts:
        digest.update(hashlib.sha256(part).digest())
    return digest.hexdigest()[:16]


def _resolve_mesh(filename: str, urdf: Path, packages: tuple[Path, ...]) -> Path | None:
    if filename.startswith("file://"):
        return Path(filename[len("file://") :])
    if not filename.startswith(PACKAGE):
        return (urdf.parent / filename).resolve()
    package, _, rest = filename[len(PACKAGE) :].partition("/")
    for folder in packages:
        for candidate in (folder / package / rest, folder / rest):
            if candidate.is_file():
                return candidate.resolve()
    for parent in urdf.resolve().parents:
        candidates = [parent / rest] if parent.name == package else []
        for candidate in [*candidates, parent / package / rest]:
            if candidate.is_file():
                return candidate.resolve()
    return None


def _link_of(joint: ET.Element, tag: str) -> str | None:
    node = joint.find(tag)
    return node.attrib.get("link") if node is not None else None


def _drop_world(root: ET.Element) -> None:
    """Remove a leading ``world`` link and the floating or fixed joint that hangs the robot on it."""
    children = {_link_of(j, "child") for j in root.iter("joint")}
    roots = [link for link in root.findall("link") if link.attrib.get("name") not in children]
    if len(roots) != 1:
        return
    world = roots[0]
    hanging = [j for j in root.findall("joint") if _link_of(j, "parent") == world.attrib.get("name")]
    empty = not any(world.find(tag) is not None for tag in ("visual", "collision", "inertial"))
    if empty and len(hanging) == 1 and hanging[0].attrib.get("type") in ("floating", "fixed"):
        root.remove(world)
        root.remove(hanging[0])


def prepare_tree(urdf: Path, packages: tuple[Path, ...] = ()) -> ET.Element:
    """The URDF's XML tree, prepared (see the module docstring); a missing mesh is a one-line error."""
    try:
        root = ET.fromstring(urdf_bytes(urdf))
    except ET.ParseError as exc:
        raise SpecError(str(urdf), "", f"not a readable URDF: {exc}") from None
    _drop_world(root)
    for mesh in root.iter("mesh"):
        filename = mesh.attrib.get("filename", "")
        path = _resolve_mesh(filename, urdf, packages)
        if path is None or not path.is_file():
            where = (
                f" (looked in {', '.join(map(str, packages))} and the URDF's parent folders)"
                if filename.startswith(PACKAGE)
                else ""
            )
            raise SpecError(str(urdf), "mesh", f"{filename!r} not found{where}")
        mesh.set("filename", str(path))
    return root


@lru_cache(maxsize=16)
def _prepared(urdf: Path, packages: tuple[Path, ...], digest: str) -> str:
    return ET.tostring(prepare_tree(urdf, packages), encoding="unicode")


def prepared_urdf(urdf: Path, packages: tuple[Path, ...] = ()) -> str:
    """The prepared URDF text (cached by the file's content)."""
    return _prepared(urdf, packages, content_hash(urdf_bytes(urdf)))


def mimic_rules(urdf_text: str) -> list[MimicRule]:
    root = ET.fromstring(urdf_text)
    rules = []
    for joint in root.iter("joint"):
        mimic = joint.find("mimic")
        if mimic is None:
            continue
        rules.append(
            MimicRule(
                joint=joint.attrib["name"],
                source=mimic.attrib["joint"],
                multiplier=float(mimic.attrib.get("multiplier", 1.0)),
                offset=float(mimic.attrib.get("offset", 0.0)),
            )
        )
    return rules
