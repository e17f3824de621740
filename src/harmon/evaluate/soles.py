"""Height of each sole above the floor, from the foot links' collision primitives in the URDF.

The GR1 foot collision is two cylinders along the foot whose lowest line lies ``sole_offset``
below the foot frame. For a tilted foot the lowest point of a cylinder is on one of its end
circles: ``end_z - radius * sqrt(1 - axis_z**2)``. Feet without primitive collision shapes (mesh
feet) fall back to the lowest corner of the spec's sole rectangle.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cache

import numpy as np

from harmon.evaluate.kinematics import MotionKinematics


@dataclass(frozen=True)
class Primitive:
    """A collision shape in its link frame."""

    kind: str  # "cylinder", "box" or "sphere"
    center: np.ndarray  # (3,) [m] in the link frame
    rot: np.ndarray  # (3, 3) shape frame in the link frame
    size: tuple[float, ...]  # cylinder (radius, length), box (x, y, z), sphere (radius,) [m]


def _rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


@cache
def link_primitives(urdf_text: str, link: str) -> tuple[Primitive, ...]:
    """Primitive collision shapes (cylinders, boxes, spheres) of ``link`` in a URDF's text (the cache
    key is the content, not a path); meshes are skipped."""
    root = ET.fromstring(urdf_text)
    shapes = []
    for node in root.iter("link"):
        if node.attrib.get("name") != link:
            continue
        for col in node.findall("collision"):
            origin = col.find("origin")
            xyz = [float(v) for v in (origin.attrib.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
            rpy = [float(v) for v in (origin.attrib.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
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
                shapes.append(Primitive(child.tag, np.array(xyz), _rpy(*rpy), size))
    return tuple(shapes)


def _lowest(shape: Primitive, pos: np.ndarray, rot: np.ndarray) -> np.ndarray:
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


def sole_heights(kin: MotionKinematics) -> np.ndarray:
    """(T, 2) [m] height above the floor of the lowest point of the left and right sole."""
    spec = kin.robot.spec
    out = np.empty((kin.motion.num_frames, 2))
    for side, keypoint in enumerate(("left_foot", "right_foot")):
        pos, rot = kin.position(keypoint), kin.frame_rotation(keypoint)
        shapes = link_primitives(kin.robot.urdf_text, spec.keypoints[keypoint])
        if shapes:
            out[:, side] = np.min([_lowest(s, pos, rot) for s in shapes], axis=0)
        else:
            corners = pos[:, None, :] + np.einsum("tij,kj->tki", rot, spec.sole.corners())  # (T, 4, 3)
            out[:, side] = corners[..., 2].min(axis=1)
    return out
