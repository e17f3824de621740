"""Support polygons on the floor: hulls of contact points, signed margins, projections.

Polygons are (K, 2) [m] counter-clockwise. A hull of fewer than three distinct points (a sole on
its edge) is a segment or a point: a point is never inside it, its margin is minus its distance.
"""

from __future__ import annotations

import numpy as np

AREA_EPS = 1e-8  # [m^2] hulls smaller than this are treated as segments


def hull(points: np.ndarray) -> np.ndarray:
    """(K, 2) counter-clockwise convex hull of ``points`` (N, 2) (Andrew's monotone chain: the few
    corners of two soles); fewer than three rows when they are collinear."""
    pts = sorted({(round(float(x), 9), round(float(y), 9)) for x, y in np.asarray(points, dtype=float)})
    if len(pts) < 3:
        return np.array(pts, dtype=float).reshape(-1, 2)

    def cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple[float, float]] = []
    upper: list[tuple[float, float]] = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    ring = np.array(lower[:-1] + upper[:-1])
    if len(ring) < 3 or _area(ring) < AREA_EPS:
        return np.array([pts[0], pts[-1]])  # collinear: the segment's two ends
    return ring


def _area(polygon: np.ndarray) -> float:
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _closest_on_boundary(point: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """(2,) the point of the polygon's boundary (or segment, or point) nearest ``point``."""
    if len(polygon) == 1:
        return polygon[0].copy()
    edges = np.roll(polygon, -1, axis=0) - polygon  # (K, 2)
    length2 = np.maximum(np.einsum("kd,kd->k", edges, edges), 1e-18)
    u = np.clip(np.einsum("kd,kd->k", point - polygon, edges) / length2, 0.0, 1.0)
    feet = polygon + u[:, None] * edges
    return feet[int(np.argmin(np.linalg.norm(feet - point, axis=1)))]


def signed_margin(point: np.ndarray, polygon: np.ndarray) -> float:
    """[m] distance from ``point`` (2,) to the edge of ``polygon`` (K, 2), positive inside."""
    distance = float(np.linalg.norm(point - _closest_on_boundary(point, polygon)))
    return distance if inside(point, polygon) else -distance


def inside(point: np.ndarray, polygon: np.ndarray) -> bool:
    """Whether ``point`` (2,) lies in the counter-clockwise ``polygon`` (K >= 3, 2)."""
    if len(polygon) < 3:
        return False
    edges = np.roll(polygon, -1, axis=0) - polygon
    rel = point - polygon
    return bool(np.all(edges[:, 0] * rel[:, 1] - edges[:, 1] * rel[:, 0] >= 0.0))


def project(point: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """(2,) ``point`` itself when inside ``polygon``, else the nearest point of its boundary."""
    return np.array(point, dtype=float) if inside(point, polygon) else _closest_on_boundary(point, polygon)


def project_many(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """(N, 2) ``project`` of each of ``points`` (N, 2) onto one ``polygon`` (K, 2)."""
    pts = np.asarray(points, dtype=float)
    if len(polygon) == 1:
        return np.repeat(polygon, len(pts), axis=0)
    edges = np.roll(polygon, -1, axis=0) - polygon  # (K, 2)
    rel = pts[:, None, :] - polygon[None]  # (N, K, 2)
    length2 = np.maximum(np.einsum("kd,kd->k", edges, edges), 1e-18)
    u = np.clip(np.einsum("nkd,kd->nk", rel, edges) / length2, 0.0, 1.0)
    feet = polygon[None] + u[..., None] * edges[None]  # (N, K, 2) nearest point of each edge
    nearest = feet[np.arange(len(pts)), np.argmin(np.linalg.norm(feet - pts[:, None], axis=2), axis=1)]
    if len(polygon) < 3:
        return nearest
    within = np.all(edges[None, :, 0] * rel[..., 1] - edges[None, :, 1] * rel[..., 0] >= 0.0, axis=1)
    return np.where(within[:, None], pts, nearest)


__all__ = ["hull", "inside", "project", "project_many", "signed_margin"]
