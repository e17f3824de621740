"""How low a foot reaches: the lowest point of a link's collision primitives from the URDF.

For a tilted foot the lowest point of a cylinder is on one of its end circles:
``end_z - radius * sqrt(1 - axis_z**2)``; of a box, its lowest corner; of a sphere, its centre minus
the radius. Feet without primitive collision shapes (mesh feet) fall back to the lowest corner of
the spec's sole rectangle. Every stage that puts soles on the floor or checks them uses this.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cache

import numpy as np

from harmon.geometry import rpy_to_matrix
from harmon.robots.model import RobotModel


@dataclass(frozen=True)
class Primitive:
    """A collision shape in its link frame."""

    kind: str  # "cylinder", "box" or "sphere"
    center: np.ndarray  # (3,) [m] in the link frame
    rot: np.ndarray  # (3, 3) shape frame in the link frame
    size: tuple[float, ...]  # cylinder (radius, length), box (x, y, z), sphere (radius,) [m]


def _floats(text: str | None) -> list[float]:
    return [float(v) for v in (text or "0 0 0").split()]


@cache
def link_primitives(urdf_text: str, link: str) -> tuple[Primitive, ...]:
    """Primitive collision shapes (cylinders, boxes, spheres) of ``link`` in a URDF's text (the cache
    key is the content, not a path); meshes are skipped."""
    shapes = []
    for node in ET.fromstring(urdf_text).iter("link"):
        if node.attrib.get("name") != link:
            continue
        for col in node.findall("collision"):
            origin = col.find("origin")
            xyz = _floats(origin.attrib.get("xyz") if origin is not None else None)
            rpy = _floats(origin.attrib.get("rpy") if origin is not None else None)
            geom = col.find("geometry")
            for child in list(geom) if geom is not None else []:
                a = child.attrib
                if child.tag == "cylinder":
                    size: tuple[float, ...] = (float(a["radius"]), float(a["length"]))
                elif child.tag == "box":
                    size = tuple(float(v) for v in a["size"].split())
                elif child.tag == "sphere":
                    size = (float(a["radius"]),)
                else:
                    continue
                shapes.append(Primitive(child.tag, np.array(xyz), rpy_to_matrix(np.array(rpy)), size))
    return tuple(shapes)


def primitive_lowest(shape: Primitive, pos: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """(T,) [m] lowest world z of ``shape`` on a link at ``pos`` (T, 3), ``rot`` (T, 3, 3)."""
    center = pos + rot @ shape.center  # (T, 3)
    frame = rot @ shape.rot  # (T, 3, 3)
    if shape.kind == "sphere":
        return center[:, 2] - shape.size[0]
    if shape.kind == "cylinder":
        radius, length = shape.size
        axis_z = frame[:, 2, 2]
        rim = radius * np.sqrt(np.clip(1.0 - axis_z**2, 0.0, 1.0))
        return center[:, 2] - 0.5 * length * np.abs(axis_z) - rim
    half = 0.5 * np.asarray(shape.size)  # box: the lowest corner
    return center[:, 2] - np.abs(frame[:, 2, :]) @ half


def lowest_point(robot: RobotModel, link: str, pos: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """(T,) [m] height of the lowest point of foot ``link`` placed at ``pos`` (T, 3), ``rot`` (T, 3, 3)."""
    shapes = link_primitives(robot.urdf_text, link)
    if shapes:
        return np.min([primitive_lowest(s, pos, rot) for s in shapes], axis=0)
    corners = pos[:, None, :] + np.einsum("tij,kj->tki", rot, robot.spec.sole.corners())  # (T, 4, 3)
    return corners[..., 2].min(axis=1)


__all__ = ["Primitive", "link_primitives", "lowest_point", "primitive_lowest"]
