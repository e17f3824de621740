"""Geometry shared by every stage: vectors, rotations, quaternions, headings, body frames.

Numpy only, batched over leading axes. Conventions: z up, radians, quaternions wxyz (the
``xyzw`` helpers convert for formats that want scalar-last); a heading (yaw) is the angle of a
frame's x axis projected on the floor, positive counter-clockwise seen from above (to the left).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike


def unit(v: ArrayLike, eps: float = 1e-12) -> np.ndarray:
    """(..., N) vectors scaled to length 1 along the last axis; a vector shorter than ``eps`` stays ~0."""
    v = np.asarray(v, dtype=np.float64)
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), eps)


def smoothstep(x: np.ndarray) -> np.ndarray:
    """Quintic ease 0 -> 1 on [0, 1] (clipped outside) with zero velocity and acceleration at both ends.

    ``10 x^3 - 15 x^4 + 6 x^5``, the minimum-jerk profile.
    """
    x = np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0)
    return x * x * x * (10.0 - 15.0 * x + 6.0 * x * x)


def angle_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(...,) [rad] angle between vectors (..., 3), in [0, pi]."""
    return np.arccos(np.clip(np.sum(unit(a) * unit(b), axis=-1), -1.0, 1.0))


def axis_rotation(axis: str, angle: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations by ``angle`` (...,) [rad] about the coordinate axis ``"x"|"y"|"z"``."""
    angle = np.asarray(angle, dtype=np.float64)
    c, s = np.cos(angle), np.sin(angle)
    one, zero = np.ones_like(angle), np.zeros_like(angle)
    if axis == "x":
        rows = ((one, zero, zero), (zero, c, -s), (zero, s, c))
    elif axis == "y":
        rows = ((c, zero, s), (zero, one, zero), (-s, zero, c))
    elif axis == "z":
        rows = ((c, -s, zero), (s, c, zero), (zero, zero, one))
    else:
        raise ValueError(f"axis must be x, y or z, got {axis!r}")
    return np.stack([np.stack(row, axis=-1) for row in rows], axis=-2)


def rot_z(yaw: np.ndarray | float) -> np.ndarray:
    """(..., 3, 3) rotations by ``yaw`` (...,) [rad] about z (a float gives one (3, 3) matrix)."""
    return axis_rotation("z", np.asarray(yaw, dtype=np.float64))


def rpy_to_matrix(angles: np.ndarray) -> np.ndarray:
    """(..., 3, 3) from (..., 3) [rad] roll about x, pitch about y, yaw about z: ``Rz @ Ry @ Rx``.

    The URDF ``rpy`` convention (fixed axes x, then y, then z).
    """
    a = np.asarray(angles, dtype=np.float64)
    return axis_rotation("z", a[..., 2]) @ axis_rotation("y", a[..., 1]) @ axis_rotation("x", a[..., 0])


def euler_to_matrix(angles: np.ndarray, order: str) -> np.ndarray:
    """(..., 3, 3) from (..., 3) [rad] intrinsic Euler angles applied in ``order`` (e.g. ``"zxy"``).

    ``R = R_order[0](a0) @ R_order[1](a1) @ R_order[2](a2)``: the BVH convention, where the channel
    listed first is the outermost rotation.
    """
    angles = np.asarray(angles, dtype=np.float64)
    out = axis_rotation(order[0], angles[..., 0])
    for k in range(1, len(order)):
        out = out @ axis_rotation(order[k], angles[..., k])
    return out


def axis_angle_to_matrix(rotvec: np.ndarray) -> np.ndarray:
    """(..., 3, 3) from (..., 3) axis-angle vectors [rad] (Rodrigues' formula)."""
    rotvec = np.asarray(rotvec, dtype=np.float64)
    theta = np.linalg.norm(rotvec, axis=-1, keepdims=True)  # (..., 1)
    small = theta < 1e-12
    axis = rotvec / np.where(small, 1.0, theta)
    x, y, z = axis[..., 0], axis[..., 1], axis[..., 2]
    zero = np.zeros_like(x)
    k = np.stack(
        [np.stack([zero, -z, y], -1), np.stack([z, zero, -x], -1), np.stack([-y, x, zero], -1)], -2
    )  # (..., 3, 3) cross-product matrix of the unit axis
    s = np.sin(theta)[..., None]
    c = np.cos(theta)[..., None]
    eye = np.broadcast_to(np.eye(3), k.shape)
    return eye + s * k + (1.0 - c) * (k @ k)


def matrix_to_axis_angle(rot: np.ndarray) -> np.ndarray:
    """(..., 3) axis-angle vectors [rad], angle in [0, pi], of rotations (..., 3, 3) (inverse of Rodrigues)."""
    rot = np.asarray(rot, dtype=np.float64)
    # the skew part is sin(angle) * axis; the trace gives cos(angle)
    vec = 0.5 * np.stack(
        [rot[..., 2, 1] - rot[..., 1, 2], rot[..., 0, 2] - rot[..., 2, 0], rot[..., 1, 0] - rot[..., 0, 1]], -1
    )
    cos = 0.5 * (rot[..., 0, 0] + rot[..., 1, 1] + rot[..., 2, 2] - 1.0)
    sin = np.linalg.norm(vec, axis=-1)
    angle = np.arctan2(sin, cos)
    out = vec * np.where(sin > 1e-12, angle / np.maximum(sin, 1e-300), 1.0)[..., None]
    near_half_turn = cos < -0.9  # the skew part vanishes there: go through the quaternion instead
    if np.any(near_half_turn):
        quat = matrix_to_quat(rot[near_half_turn])  # w >= 0
        half_sin = np.linalg.norm(quat[..., 1:], axis=-1, keepdims=True)
        out[near_half_turn] = quat[..., 1:] * (2.0 * np.arctan2(half_sin, quat[..., :1]) / half_sin)
    return out


def quat_conjugate(q: np.ndarray) -> np.ndarray:
    """(..., 4) wxyz conjugate (the inverse of a unit quaternion)."""
    return np.asarray(q) * np.array([1.0, -1.0, -1.0, -1.0])


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(..., 3) vectors ``v`` rotated by unit quaternions ``q`` (..., 4) wxyz."""
    q = np.asarray(q, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    w, u = q[..., :1], q[..., 1:]
    uv = np.cross(u, v)
    return v + 2.0 * (w * uv + np.cross(u, uv))


def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(..., 4) Hamilton products ``a * b`` of wxyz quaternions (broadcast)."""
    w1, x1, y1, z1 = np.moveaxis(np.asarray(a, dtype=np.float64), -1, 0)
    w2, x2, y2, z2 = np.moveaxis(np.asarray(b, dtype=np.float64), -1, 0)
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        axis=-1,
    )


def quat_to_axis_angle(q: np.ndarray) -> np.ndarray:
    """(..., 3) axis-angle vectors [rad], angle in [0, pi], of wxyz quaternions (..., 4) (the log map;
    ``q`` and ``-q`` give the same vector)."""
    q = unit(q)
    q = q * np.where(q[..., :1] < 0.0, -1.0, 1.0)  # the shorter way round
    vec = q[..., 1:]
    half_sin = np.linalg.norm(vec, axis=-1, keepdims=True)
    angle = 2.0 * np.arctan2(half_sin, q[..., :1])  # (..., 1)
    # angle / sin(angle / 2) -> 2 as the rotation vanishes
    scale = np.where(half_sin > 1e-12, angle / np.maximum(half_sin, 1e-300), 2.0)
    return vec * scale


def quat_continuous(q: np.ndarray) -> np.ndarray:
    """Copy of wxyz quaternions (T, ..., 4) with signs chosen along axis 0 so that consecutive ones
    are in the same hemisphere (no sign flip between frames); the first frame keeps its sign."""
    out = np.array(q, dtype=np.float64, copy=True)
    for t in range(1, len(out)):
        flip = np.sum(out[t] * out[t - 1], axis=-1) < 0.0
        out[t][flip] *= -1.0
    return out


def quat_slerp(a: np.ndarray, b: np.ndarray, w: np.ndarray) -> np.ndarray:
    """(..., 4) unit wxyz quaternions between ``a`` and ``b`` at weights ``w`` (...,) along the shorter
    arc (constant angular speed); ``w = 0`` gives ``a``, ``w = 1`` gives ``b`` or ``-b``."""
    a, b = unit(a), unit(b)
    dot = np.sum(a * b, axis=-1, keepdims=True)
    b = np.where(dot < 0.0, -b, b)
    dot = np.clip(np.abs(dot), 0.0, 1.0)
    w = np.asarray(w, dtype=np.float64)[..., None]
    theta = np.arccos(dot)
    sin_t = np.sin(theta)
    near = sin_t < 1e-8
    safe = np.where(near, 1.0, sin_t)
    wa = np.where(near, 1.0 - w, np.sin((1.0 - w) * theta) / safe)
    wb = np.where(near, w, np.sin(w * theta) / safe)
    return unit(wa * a + wb * b)


def quat_heading(q: np.ndarray) -> np.ndarray:
    """(...,) [rad] yaw of the body x axis projected on the floor, for wxyz quaternions (..., 4)."""
    w, x, y, z = np.moveaxis(np.asarray(q, dtype=np.float64), -1, 0)
    return np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def matrix_heading(rot: np.ndarray) -> np.ndarray:
    """(...,) [rad] yaw of a frame's x axis projected on the floor, for rotations (..., 3, 3)."""
    rot = np.asarray(rot)
    return np.arctan2(rot[..., 1, 0], rot[..., 0, 0])


def wxyz_to_xyzw(quat: np.ndarray) -> np.ndarray:
    """(..., 4) scalar-first quaternions reordered scalar-last."""
    quat = np.asarray(quat)
    return np.concatenate([quat[..., 1:], quat[..., :1]], axis=-1)


def xyzw_to_wxyz(quat: np.ndarray) -> np.ndarray:
    """(..., 4) scalar-last quaternions reordered scalar-first."""
    quat = np.asarray(quat)
    return np.concatenate([quat[..., 3:], quat[..., :3]], axis=-1)


def matrix_to_quat(rot: np.ndarray) -> np.ndarray:
    """(..., 4) unit wxyz quaternions (w >= 0) of rotations (..., 3, 3)."""
    m = np.asarray(rot, dtype=np.float64)
    t = np.stack(
        [
            1.0 + m[..., 0, 0] + m[..., 1, 1] + m[..., 2, 2],
            1.0 + m[..., 0, 0] - m[..., 1, 1] - m[..., 2, 2],
            1.0 - m[..., 0, 0] + m[..., 1, 1] - m[..., 2, 2],
            1.0 - m[..., 0, 0] - m[..., 1, 1] + m[..., 2, 2],
        ],
        axis=-1,
    )  # (..., 4) four times the squares of w, x, y, z
    k = np.argmax(t, axis=-1)[..., None]  # the best-conditioned component
    big = np.sqrt(np.maximum(np.take_along_axis(t, k, axis=-1), 1e-300))  # (..., 1) 2 |q_k|
    # off-diagonal sums and differences give 4 q_i q_j for every pair
    wx = m[..., 2, 1] - m[..., 1, 2]
    wy = m[..., 0, 2] - m[..., 2, 0]
    wz = m[..., 1, 0] - m[..., 0, 1]
    xy = m[..., 0, 1] + m[..., 1, 0]
    xz = m[..., 0, 2] + m[..., 2, 0]
    yz = m[..., 1, 2] + m[..., 2, 1]
    rows = np.stack(
        [
            np.stack([t[..., 0], wx, wy, wz], -1),
            np.stack([wx, t[..., 1], xy, xz], -1),
            np.stack([wy, xy, t[..., 2], yz], -1),
            np.stack([wz, xz, yz, t[..., 3]], -1),
        ],
        axis=-2,
    )  # (..., 4, 4) 4 q_i q_j
    q = np.take_along_axis(rows, k[..., None], axis=-2)[..., 0, :] / (2.0 * big)
    q = q * np.where(q[..., :1] < 0.0, -1.0, 1.0)
    return unit(q)


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations of wxyz quaternions (..., 4) (normalised first)."""
    w, x, y, z = np.moveaxis(unit(q), -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=-2,
    )


def yaw_quat(yaw: np.ndarray | float) -> np.ndarray:
    """(..., 4) wxyz quaternions of rotations by ``yaw`` (...,) [rad] about z."""
    half = 0.5 * np.asarray(yaw, dtype=np.float64)
    zero = np.zeros_like(half)
    return np.stack([np.cos(half), zero, zero, np.sin(half)], axis=-1)


def world_to_heading(vectors: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """(..., 2 or 3) world vectors expressed in the heading frame ``yaw`` (...,) [rad] (z unchanged).

    The heading frame has x along the heading on the floor, y to its left, z up.
    """
    v = np.asarray(vectors, dtype=np.float64)
    c, s = np.cos(yaw), np.sin(yaw)
    out = v.copy()
    out[..., 0] = c * v[..., 0] + s * v[..., 1]
    out[..., 1] = -s * v[..., 0] + c * v[..., 1]
    return out


def heading_to_world(vectors: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """(..., 2 or 3) heading-frame vectors (see ``world_to_heading``) expressed in the world."""
    return world_to_heading(vectors, -np.asarray(yaw, dtype=np.float64))
