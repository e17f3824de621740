"""The geometry module agrees with scipy and with hand-computed cases."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from harmon.geometry import (
    angle_between,
    axis_angle_to_matrix,
    euler_to_matrix,
    heading_to_world,
    matrix_heading,
    matrix_to_axis_angle,
    matrix_to_quat,
    quat_conjugate,
    quat_heading,
    quat_multiply,
    quat_rotate,
    quat_to_matrix,
    rot_z,
    rpy_to_matrix,
    smoothstep,
    unit,
    world_to_heading,
    wxyz_to_xyzw,
    xyzw_to_wxyz,
    yaw_quat,
)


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


def test_matrix_to_axis_angle_inverts_rodrigues_and_matches_scipy():
    rng = np.random.default_rng(1)
    rotvec = rng.normal(size=(50, 3))
    rotvec *= (rng.uniform(0, np.pi - 1e-3, size=50) / np.linalg.norm(rotvec, axis=1))[:, None]
    rotvec[0] = 0.0
    rotvec[1] = [1e-9, 0.0, 0.0]
    back = matrix_to_axis_angle(axis_angle_to_matrix(rotvec))
    assert np.allclose(back, rotvec, atol=1e-9)
    mats = Rotation.from_rotvec(rotvec).as_matrix()
    assert np.allclose(matrix_to_axis_angle(mats), Rotation.from_matrix(mats).as_rotvec(), atol=1e-9)
    half_turn = np.degrees(np.linalg.norm(matrix_to_axis_angle(rot_z(np.pi))))
    assert abs(half_turn - 180.0) < 1e-6


def test_quat_rotate_wxyz_and_inverse():
    half = np.pi / 4  # a 90 degree turn about y
    q = np.array([np.cos(half), 0.0, np.sin(half), 0.0])
    assert np.allclose(quat_rotate(q, [1.0, 0.0, 0.0]), [0.0, 0.0, -1.0])
    assert np.allclose(quat_rotate(quat_conjugate(q), quat_rotate(q, [0.2, 0.5, -0.1])), [0.2, 0.5, -0.1])


def _random_rotations(n: int, seed: int) -> Rotation:
    return Rotation.random(n, random_state=seed)


def test_unit_vectors_have_length_one_and_zero_stays_zero():
    v = np.array([[3.0, 4.0, 0.0], [0.0, 0.0, 0.0], [1e-3, 0.0, 0.0]])
    out = unit(v)
    assert np.allclose(np.linalg.norm(out[[0, 2]], axis=-1), 1.0)
    assert np.allclose(out[0], [0.6, 0.8, 0.0])
    assert np.all(out[1] == 0.0)


def test_smoothstep_ends_still_and_is_monotone():
    x = np.linspace(-0.5, 1.5, 401)
    y = smoothstep(x)
    assert y[0] == 0.0 and y[-1] == 1.0 and smoothstep(0.5) == pytest.approx(0.5)
    assert np.all(np.diff(y) >= 0.0)
    eps = 1e-4  # zero slope at both ends
    assert smoothstep(eps) / eps < 1e-6 and (1.0 - smoothstep(1.0 - eps)) / eps < 1e-6


def test_angle_between_in_degrees():
    assert np.degrees(angle_between(np.array([1.0, 0, 0]), np.array([1.0, 1.0, 0]))) == pytest.approx(45.0)
    assert np.degrees(angle_between(np.array([1.0, 0, 0]), np.array([-2.0, 0, 0]))) == pytest.approx(180.0)


def test_rot_z_and_yaw_quat_match_scipy():
    yaw = np.linspace(-3.0, 3.0, 7)
    expected = Rotation.from_euler("z", yaw[:, None])
    assert np.allclose(rot_z(yaw), expected.as_matrix())
    assert rot_z(0.3).shape == (3, 3)
    assert np.allclose(xyzw_to_wxyz(expected.as_quat()), yaw_quat(yaw))


def test_rpy_is_the_urdf_fixed_axis_convention():
    rpy = np.random.default_rng(2).uniform(-3, 3, size=(6, 3))
    assert np.allclose(rpy_to_matrix(rpy), Rotation.from_euler("xyz", rpy).as_matrix())  # extrinsic x, y, z


def test_quaternion_matrix_round_trip_matches_scipy():
    r = _random_rotations(50, 3)
    wxyz = xyzw_to_wxyz(r.as_quat())
    assert np.allclose(quat_to_matrix(wxyz), r.as_matrix())
    back = matrix_to_quat(r.as_matrix())
    assert np.all(back[:, 0] >= 0.0)
    assert np.allclose(np.abs(np.sum(back * wxyz, axis=-1)), 1.0)  # the same rotation (q or -q)
    # near 180 degrees, where the w-based formula is ill-conditioned
    flip = Rotation.from_rotvec(np.array([[np.pi - 1e-9, 0, 0], [0, np.pi, 0], [0.3, 0.4, np.pi]]))
    assert np.allclose(quat_to_matrix(matrix_to_quat(flip.as_matrix())), flip.as_matrix(), atol=1e-8)


def test_quat_multiply_and_order_conversions_match_scipy():
    a, b = _random_rotations(10, 4), _random_rotations(10, 5)
    prod = quat_multiply(xyzw_to_wxyz(a.as_quat()), xyzw_to_wxyz(b.as_quat()))
    expected = xyzw_to_wxyz((a * b).as_quat())
    assert np.allclose(np.abs(np.sum(prod * expected, axis=-1)), 1.0)
    assert np.allclose(wxyz_to_xyzw(xyzw_to_wxyz(a.as_quat())), a.as_quat())


def test_heading_of_quaternions_and_matrices_after_pitch_and_roll():
    r = Rotation.from_euler("ZYX", [[0.7, 0.3, -0.2], [-2.5, -0.4, 0.1]])  # yaw, then pitch and roll
    assert np.allclose(quat_heading(xyzw_to_wxyz(r.as_quat())), [0.7, -2.5])
    assert np.allclose(matrix_heading(r.as_matrix()), [0.7, -2.5])


def test_world_and_heading_frames_are_inverse():
    rng = np.random.default_rng(6)
    v, yaw = rng.normal(size=(8, 3)), rng.uniform(-3, 3, size=8)
    body = world_to_heading(v, yaw)
    assert np.allclose(body, np.einsum("tji,tj->ti", Rotation.from_euler("z", yaw[:, None]).as_matrix(), v))
    assert np.allclose(heading_to_world(body, yaw), v)
    # a robot facing +y (yaw 90 degrees): a world step along +y is forward, along +x is to its right
    assert np.allclose(world_to_heading(np.array([[0.0, 1.0], [1.0, 0.0]]), np.pi / 2), [[1.0, 0.0], [0.0, -1.0]])
