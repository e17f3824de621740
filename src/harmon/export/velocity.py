"""Velocities of a sampled trajectory by finite differences, on the group each quantity lives on.

Vectors (positions, joint angles) use central differences inside and one-sided ones at the two
ends, ``np.gradient``'s rule. Rotations use the same stencil on SO(3): the world-frame angular
velocity at frame ``k`` is ``log(q[k+1] * q[k-1]^-1) / (2 dt)`` (one-sided at the ends), the
rotation vector of the turn between the neighbours, so it is exact for a constant-rate turn and
never crosses a quaternion sign flip. A single frame has zero velocity.
"""

from __future__ import annotations

import numpy as np

from harmon.geometry import quat_conjugate, quat_multiply, quat_to_axis_angle


def vector_rate(values: np.ndarray, fps: float) -> np.ndarray:
    """(T, ...) time derivative [unit/s] of samples (T, ...) taken at ``fps`` [Hz]."""
    values = np.asarray(values, dtype=np.float64)
    if len(values) < 2:
        return np.zeros_like(values)
    return np.gradient(values, 1.0 / fps, axis=0)


def angular_velocity(quat: np.ndarray, fps: float) -> np.ndarray:
    """(T, ..., 3) [rad/s] world-frame angular velocity of wxyz orientations (T, ..., 4) at ``fps``."""
    quat = np.asarray(quat, dtype=np.float64)
    out = np.zeros((*quat.shape[:-1], 3))
    if len(quat) < 2:
        return out

    def turn(later: np.ndarray, earlier: np.ndarray) -> np.ndarray:
        return quat_to_axis_angle(quat_multiply(later, quat_conjugate(earlier)))

    out[1:-1] = turn(quat[2:], quat[:-2]) * (fps / 2.0)
    out[0] = turn(quat[1], quat[0]) * fps
    out[-1] = turn(quat[-1], quat[-2]) * fps
    return out


__all__ = ["angular_velocity", "vector_rate"]
