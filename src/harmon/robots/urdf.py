"""Locating a robot's URDF and reading what Pinocchio does not keep (mimic rules)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from harmon.errors import MissingDependencyError


@dataclass(frozen=True)
class MimicRule:
    """``joint = multiplier * source + offset``, as in the URDF ``<mimic>`` tag."""

    joint: str
    source: str
    multiplier: float
    offset: float  # [rad]


def urdf_path(description: str) -> Path:
    """Path of a URDF shipped by ``fourier-robot-descriptions``."""
    try:
        from fourier_robot_descriptions.fourier import PACKAGE_PATH
    except ImportError as exc:  # pragma: no cover - a hard dependency
        raise MissingDependencyError("the robot model", "pip install fourier-robot-descriptions") from exc
    path = Path(PACKAGE_PATH) / f"{description}.urdf"
    if not path.is_file():
        raise MissingDependencyError(f"robot description {description!r}", f"the file {path}")
    return path


def mimic_rules(path: Path) -> list[MimicRule]:
    root = ET.parse(path).getroot()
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
