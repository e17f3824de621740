"""The sole rectangle of a foot, from the collision shapes of the foot link (and links fixed to it).

Every shape is sampled in the foot frame (box corners, cylinder rims, sphere extremes, mesh
vertices); the lowest point gives the sole's depth below the foot frame, and the points within
``BAND`` of it its extent along x and y. Without collision shapes the visual shapes are used, and
the result is marked as a guess.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

from harmon.geometry import rpy_to_matrix
from harmon.robots.infer.kinematics import Kinematics

BAND = 0.005  # [m] points this close to the lowest one touch the floor
RIM = 24  # samples per cylinder end circle


@dataclass(frozen=True)
class SoleDraft:
    offset: float  # [m] foot frame height above the sole
    half_length: float  # [m]
    half_width: float  # [m]
    center_x: float  # [m]
    center_y: float  # [m]
    source: str  # "collision" or "visual"


def _shape_points(geometry: ET.Element) -> np.ndarray:
    """(P, 3) points on a URDF shape in its own frame."""
    from harmon.robots.mujoco_model import read_stl

    a = geometry.attrib
    if geometry.tag == "box":
        half = 0.5 * np.array([float(v) for v in a["size"].split()])
        return np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    if geometry.tag == "cylinder":
        r, length = float(a["radius"]), float(a["length"])
        t = np.linspace(0, 2 * np.pi, RIM, endpoint=False)
        ring = np.column_stack([r * np.cos(t), r * np.sin(t)])
        return np.vstack([np.column_stack([ring, np.full(RIM, z)]) for z in (-0.5 * length, 0.5 * length)])
    if geometry.tag == "sphere":
        r = float(a["radius"])
        return np.vstack([np.eye(3) * r, -np.eye(3) * r])
    if geometry.tag == "mesh":
        vertices, _ = read_stl(a["filename"])
        scale = np.array([float(v) for v in a.get("scale", "1 1 1").split()])
        return vertices.astype(np.float64) * scale
    return np.zeros((0, 3))


def _link_points(root: ET.Element, link: str, kind: str) -> np.ndarray:
    out = []
    for node in root.findall("link"):
        if node.attrib.get("name") != link:
            continue
        for element in node.findall(kind):
            origin = element.find("origin")
            xyz = np.array(
                [float(v) for v in (origin.attrib.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
            )
            rpy = [float(v) for v in (origin.attrib.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
            geometry = element.find("geometry")
            for shape in list(geometry) if geometry is not None else []:
                out.append(_shape_points(shape) @ rpy_to_matrix(np.array(rpy)).T + xyz)
    return np.vstack(out) if out else np.zeros((0, 3))


def read_sole(kin: Kinematics, foot: str) -> SoleDraft | None:
    """The sole under ``foot`` (a link), or None when neither collision nor visual shapes exist."""
    root = ET.fromstring(kin.text)
    fixed = sorted(kin.tree.rigid_links(foot))
    to_foot_rot, foot_pos = kin.frame_rot(foot).T, kin.frame_pos(foot)
    for kind in ("collision", "visual"):
        points = []
        for link in fixed:
            local = _link_points(root, link, kind)
            if len(local):
                world = local @ kin.frame_rot(link).T + kin.frame_pos(link)
                points.append((world - foot_pos) @ to_foot_rot.T)
        if points:
            p = np.vstack(points)
            low = float(p[:, 2].min())
            touch = p[p[:, 2] <= low + BAND]
            (x0, y0), (x1, y1) = touch[:, :2].min(axis=0), touch[:, :2].max(axis=0)
            return SoleDraft(
                offset=round(-low, 4),
                half_length=round(0.5 * (x1 - x0), 4),
                half_width=round(max(0.5 * (y1 - y0), 0.005), 4),
                center_x=round(0.5 * (x0 + x1), 4),
                center_y=round(0.5 * (y0 + y1), 4),
                source=kind,
            )
    return None
