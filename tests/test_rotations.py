"""Batched rotation helpers agree with scipy and with hand-computed cases."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from harmon.motion.rotations import axis_angle_to_matrix, euler_to_matrix, quat_conjugate, quat_rotate


@pytest.mark.parametrize("order", ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"])
def test_euler_matches_scipy_intrinsic(order):
    angles = np.random.default_rng(0).uniform(-3, 3, size=(5, 3))
    expected = Rotation.from_euler(order.upper(), angles).as_matrix()
    assert np.allclose(euler_to_matrix(angles, order), expected)


def test_axis_angle_quarter_turn_about_z_and_zero():
    rot = axis_angle_to_matrix(np.array([[0.0, 0.0, np.pi / 2], [0.0, 0.0, 0.0]]))
    assert np.allclose(rot[0] @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    assert np.allclose(rot[1], np.eye(3))
    rotvec = np.random.default_rng(1).normal(size=(4, 3))
    assert np.allclose(axis_angle_to_matrix(rotvec), Rotation.from_rotvec(rotvec).as_matrix())


def test_quat_rotate_wxyz_and_inverse():
    half = np.pi / 4  # a 90 degree turn about y
    q = np.array([np.cos(half), 0.0, np.sin(half), 0.0])
    assert np.allclose(quat_rotate(q, [1.0, 0.0, 0.0]), [0.0, 0.0, -1.0])
    assert np.allclose(quat_rotate(quat_conjugate(q), quat_rotate(q, [0.2, 0.5, -0.1])), [0.2, 0.5, -0.1])
