"""The camera faces the robot (its left on the image's right), follows the pelvis and frames every point."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import UnknownNameError
from harmon.render.camera import (
    ELEVATION,
    LABEL_CORNER,
    camera_axes,
    camera_track,
    fit_distance,
    follow_azimuths,
    heading,
    project,
    smooth_xy,
    view_azimuth,
)


def _yaw_quat(yaw: float) -> np.ndarray:
    return np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])


@pytest.mark.parametrize("yaw", [0.0, 0.7, -2.0])
def test_heading_reads_the_yaw_of_a_quaternion(yaw):
    assert heading(_yaw_quat(yaw)) == pytest.approx(yaw)


@pytest.mark.parametrize("yaw_deg", [0.0, 30.0, -120.0])
def test_front_view_looks_at_the_robot_with_its_left_on_the_image_right(yaw_deg):
    yaw = np.radians(yaw_deg)
    forward, right, up = camera_axes(view_azimuth("front", yaw), 0.0)
    robot_forward = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    robot_left = np.array([-np.sin(yaw), np.cos(yaw), 0.0])
    assert forward @ robot_forward == pytest.approx(-1.0)  # looking back at the robot's front
    assert right @ robot_left == pytest.approx(1.0)
    assert up == pytest.approx([0.0, 0.0, 1.0])


def test_side_view_stands_on_the_robots_left_and_sees_it_face_the_image_left():
    forward, right, _ = camera_axes(view_azimuth("side", 0.0), 0.0)
    assert forward == pytest.approx([0.0, -1.0, 0.0])  # from +y (the robot's left) towards it
    assert right @ np.array([1.0, 0.0, 0.0]) == pytest.approx(-1.0)  # its front points left


def test_unknown_view_lists_the_valid_ones():
    with pytest.raises(UnknownNameError, match="front, side"):
        view_azimuth("top", 0.0)


def test_smoothing_keeps_a_steady_walk_and_removes_sway():
    fps = 30.0
    t = np.arange(150) / fps
    walk = np.column_stack([0.5 * t, 0.04 * np.sin(2 * np.pi * 1.0 * t)])  # 4 cm sway at 1 Hz
    smooth = smooth_xy(walk, fps)
    assert np.abs(smooth[:, 0] - walk[:, 0]).max() < 0.005  # no lag, not even at the ends
    assert np.abs(smooth[30:-30, 1]).max() < 0.01
    assert smooth_xy(walk[:1], fps) == pytest.approx(walk[:1])


@pytest.mark.parametrize("azimuth", [180.0, -90.0, 37.0])
def test_fitted_distance_keeps_every_point_in_view_with_little_waste(azimuth):
    rng = np.random.default_rng(1)
    points = rng.uniform([-0.8, -0.8, -1.0], [0.8, 0.8, 1.1], size=(500, 3))
    d = fit_distance(points, azimuth, ELEVATION, 45.0, keep_clear=None)
    x, y = project(points, azimuth, ELEVATION, d, 45.0)
    extent = max(np.abs(x).max(), np.abs(y).max())
    assert 0.85 < extent <= 1.0


def test_nothing_is_drawn_where_the_frame_index_goes():
    points = np.array([[0.0, 0.0, -1.0], [0.0, -0.6, 1.0], [0.0, 0.6, 1.0]])  # hands up, both sides
    free = fit_distance(points, 180.0, 0.0, 45.0, keep_clear=None)
    d = fit_distance(points, 180.0, 0.0, 45.0)
    x, y = project(points, 180.0, 0.0, d, 45.0)
    assert not np.any((x > LABEL_CORNER[0]) & (y > LABEL_CORNER[1]))
    assert free < d < 1.5 * free


def test_track_follows_the_pelvis_at_a_fixed_height_and_distance():
    fps = 30.0
    n = 90
    times = np.arange(n) / fps
    pelvis = np.column_stack([np.linspace(0.0, 2.0, n), np.zeros(n)])
    body = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 1.9], [0.0, 0.5, 1.2], [0.0, -0.5, 1.2]])
    frames = np.arange(0, n, 10)
    points = np.stack([body + [pelvis[k, 0], 0.0, 0.0] for k in frames])
    track = camera_track(times, pelvis, points, frames, yaw0=0.0, view="front", fovy=45.0, fps=fps)
    assert track.azimuth == pytest.approx(180.0)
    assert np.ptp(track.lookat[:, 2]) == 0.0 and track.lookat[0, 2] == pytest.approx(0.95)
    assert track.lookat[45, 0] == pytest.approx(pelvis[45, 0], abs=0.02)
    middle = track.at(45.5 / fps)
    assert middle.lookat[0] == pytest.approx(0.5 * (track.lookat[45, 0] + track.lookat[46, 0]))
    assert middle.distance == track.distance


def test_a_turning_camera_follows_the_heading_smoothly_and_keeps_everything_in_view():
    fps = 30.0
    n = 120
    times = np.arange(n) / fps
    headings = np.where(times < 2.0, 0.0, np.pi / 2)  # a sudden quarter turn at 2 s
    azimuths = follow_azimuths("front", headings, fps)
    assert azimuths[0] == pytest.approx(180.0, abs=0.5) and azimuths[-1] == pytest.approx(270.0, abs=0.5)
    assert np.abs(np.diff(azimuths)).max() < 5.0  # [deg] per frame: no jump
    body = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 1.9], [0.0, 0.6, 1.2], [0.0, -0.6, 1.2]])
    frames = np.arange(0, n, 10)
    points = np.stack([body for _ in frames])
    track = camera_track(
        times, np.zeros((n, 2)), points, frames, yaw0=0.0, view="front", fovy=45.0, fps=fps, headings=headings
    )
    assert track.camera == "follow-heading" and track.at(3.9).azimuth == pytest.approx(azimuths[-3], abs=1.0)
    for k in frames:
        pose = track.at(k / fps)
        x, y = project(body - pose.lookat, pose.azimuth, ELEVATION, pose.distance, 45.0)
        assert np.all(np.abs(x) <= 1.0) and np.all(np.abs(y) <= 1.0)
