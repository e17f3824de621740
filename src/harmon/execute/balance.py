"""Balance while standing: centre of mass and ZMP against the support polygon of the feet.

For each control tick of the planned whole-body motion:

- centre of mass from Pinocchio (URDF inertias);
- support polygon: convex hull of the sole rectangles (``sole_half_length``, ``sole_half_width``,
  ``sole_center_x`` of the robot spec, ``sole_offset`` below the foot frame) of the feet whose sole
  centre is within ``contact_height`` of the floor;
- ZMP from the kinematic motion with the cart-table model: ``p = c_xy - c_z * a_xy / (g + a_z)``,
  ``a`` the CoM acceleration by finite differences of the CoM lightly smoothed
  (Gaussian ``smoothing_s``) so that the second difference does not amplify sampling noise;
- margin: signed distance from the point to the polygon's edge, positive inside [cm].

Reported per standing segment of the locomotion plan (walking balance is the walking controller's).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from scipy.ndimage import gaussian_filter1d
from scipy.spatial import ConvexHull, QhullError

from harmon.execute.locomotion import Segment
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

GRAVITY = 9.81  # [m/s^2]


@dataclass(frozen=True)
class BalanceConfig:
    contact_height: float = 0.02  # [m] sole centre this close to the floor counts as support
    smoothing_s: float = 0.04  # [s] Gaussian sigma on the CoM before differentiating


def center_of_mass(robot: RobotModel, motion: RobotMotion) -> np.ndarray:
    """(T, 3) [m] whole-body centre of mass in the world."""
    q = robot.to_q(motion.root_pos, motion.root_quat, robot.reorder(motion))
    return np.array([pin.centerOfMass(robot.model, robot.data, qt) for qt in q])


def sole_corners(robot: RobotModel, motion: RobotMotion) -> np.ndarray:
    """(T, 2, 4, 3) [m] world corners of the left and right soles."""
    spec = robot.spec
    pos, rot = robot.motion_frames(motion, list(spec.foot_frames))  # (T, 2, 3), (T, 2, 3, 3)
    hl, hw, cx, cy = spec.sole_half_length, spec.sole_half_width, spec.sole_center_x, spec.sole_center_y
    local = np.array([[cx + hl, hw, 0], [cx + hl, -hw, 0], [cx - hl, -hw, 0], [cx - hl, hw, 0]], dtype=float)
    local[:, 1] += cy
    local[:, 2] = -spec.sole_offset
    return pos[:, :, None, :] + np.einsum("tfij,kj->tfki", rot, local)


def signed_margin(point: np.ndarray, polygon: np.ndarray) -> float:
    """[m] distance from ``point`` (2,) to the edge of a convex counter-clockwise ``polygon`` (K, 2); + inside."""
    edges = np.roll(polygon, -1, axis=0) - polygon
    normals = np.column_stack([edges[:, 1], -edges[:, 0]]) / np.linalg.norm(edges, axis=1, keepdims=True)  # outward
    offsets = np.einsum("kd,kd->k", point[None] - polygon, normals)  # (K,) [m] + outside an edge
    if np.all(offsets <= 0):
        return float(-offsets.max())
    # outside: distance to the nearest edge segment
    best = np.inf
    for a, e in zip(polygon, edges, strict=True):
        u = np.clip(np.dot(point - a, e) / np.dot(e, e), 0.0, 1.0)
        best = min(best, float(np.linalg.norm(point - (a + u * e))))
    return -best


def support_polygon(corners: np.ndarray, contact_height: float) -> np.ndarray | None:
    """(K, 2) counter-clockwise hull of the soles touching the floor (corners (2, 4, 3)); None in flight."""
    touching = [c for c in corners if c[:, 2].mean() <= contact_height]
    if not touching:
        return None
    pts = np.concatenate(touching)[:, :2]
    try:
        hull = ConvexHull(pts)
    except QhullError:
        return None
    return pts[hull.vertices]  # scipy orders 2-D hull vertices counter-clockwise


def balance_report(
    robot: RobotModel, motion: RobotMotion, segments: tuple[Segment, ...], config: BalanceConfig = BalanceConfig()
) -> dict:
    """CoM and ZMP margins [cm] over the standing segments of ``motion`` (at the control rate)."""
    com = center_of_mass(robot, motion)
    dt = 1.0 / motion.fps
    smooth = gaussian_filter1d(com, sigma=max(config.smoothing_s / dt, 1e-6), axis=0, mode="nearest")
    acc = np.gradient(np.gradient(smooth, dt, axis=0), dt, axis=0)
    zmp = com[:, :2] - com[:, 2:3] * acc[:, :2] / (GRAVITY + acc[:, 2:3])
    corners = sole_corners(robot, motion)
    out = []
    for seg in segments:
        if seg.mode != "stand":
            continue
        ticks = np.arange(int(round(seg.start * motion.fps)), int(round(seg.end * motion.fps)) + 1)
        com_m, zmp_m = [], []
        for k in ticks:
            poly = support_polygon(corners[k], config.contact_height)
            if poly is None:
                com_m.append(np.nan)
                zmp_m.append(np.nan)
                continue
            com_m.append(signed_margin(com[k, :2], poly))
            zmp_m.append(signed_margin(zmp[k], poly))
        com_margin, zmp_margin = np.array(com_m), np.array(zmp_m)  # (K,) [m]
        out.append(
            {
                "start_s": round(seg.start, 3),
                "end_s": round(seg.end, 3),
                "com_margin_min_cm": _cm(np.nanmin(com_margin) if np.isfinite(com_margin).any() else np.nan),
                "zmp_margin_min_cm": _cm(np.nanmin(zmp_margin) if np.isfinite(zmp_margin).any() else np.nan),
                "com_inside_share": round(float(np.mean(com_margin > 0)), 4),
                "zmp_inside_share": round(float(np.mean(zmp_margin > 0)), 4),
                "no_support_ticks": int(np.count_nonzero(~np.isfinite(com_margin))),
            }
        )
    return {"model": "cart-table ZMP from the planned CoM", "standing_segments": out}


def _cm(value: float) -> float | None:
    return None if not np.isfinite(value) else round(100 * float(value), 2)
