"""Where the render camera stands: facing the robot, following its pelvis, framing the whole motion.

Conventions (MuJoCo free camera: azimuth and elevation in degrees, azimuth 0 looks along +x):

- ``front``: the camera stands in front of the robot as it faces at frame 0 and looks back at it,
  so the robot's left arm (red) is on the image's right and its right arm (green) on the left.
- ``side``: the camera stands on the robot's left (frame-0 heading), looking at its left side;
  the robot faces the image's left and its red left arm is nearest the camera.

Camera modes: ``fixed`` keeps the azimuth of the frame-0 heading (a robot that turns is seen
turning); ``follow-heading`` turns the camera with the robot's pelvis heading, Gaussian-smoothed
like the pelvis track, so that a wave after a turn is still seen from the front.

The look-at point follows the pelvis horizontally (Gaussian-smoothed over time) at a height
that stays fixed for the whole motion; the distance is the smallest that keeps every visual geom
of every frame (arms raised above the head included) and the floor under the feet in view.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d

from harmon.errors import UnknownNameError
from harmon.geometry import quat_heading

VIEWS: tuple[str, ...] = ("front", "side")
CAMERAS: tuple[str, ...] = ("fixed", "follow-heading")
ELEVATION = -10.0  # [deg] slightly above the robot, looking down at it
SMOOTHING = 0.5  # [s] standard deviation of the Gaussian that smooths the pelvis track
MARGIN = 0.06  # fraction of the half image kept free around the robot
MIN_DISTANCE = 1.5  # [m]
LABEL_CORNER = (0.30, 0.66)  # image corner (x > 0.30, y > 0.66 in [-1, 1]) left free for the frame index


@dataclass(frozen=True)
class CameraPose:
    """One MuJoCo free-camera placement."""

    lookat: np.ndarray  # (3,) [m]
    distance: float  # [m]
    azimuth: float  # [deg]
    elevation: float  # [deg]


@dataclass(frozen=True)
class CameraTrack:
    """Camera placements over a motion; ``at(t)`` interpolates the look-at point (and the azimuth
    of a turning camera) in time."""

    times: np.ndarray  # (T,) [s]
    lookat: np.ndarray  # (T, 3) [m]
    distance: float  # [m]
    azimuth: float  # [deg] at frame 0
    elevation: float  # [deg]
    azimuths: np.ndarray | None = None  # (T,) [deg] unwrapped, when the camera follows the heading
    camera: str = "fixed"  # fixed | follow-heading

    def azimuth_at(self, t: float) -> float:
        """[deg] azimuth at time ``t`` [s]."""
        if self.azimuths is None:
            return self.azimuth
        return float(np.interp(t, self.times, self.azimuths))

    def at(self, t: float) -> CameraPose:
        lookat = np.array([np.interp(t, self.times, self.lookat[:, k]) for k in range(3)])
        return CameraPose(lookat, self.distance, self.azimuth_at(t), self.elevation)


def check_view(view: str) -> str:
    if view not in VIEWS:
        raise UnknownNameError("view", view, VIEWS)
    return view


def check_camera(camera: str) -> str:
    if camera not in CAMERAS:
        raise UnknownNameError("camera", camera, CAMERAS)
    return camera


def describe(view: str, camera: str) -> str:
    """Short caption of a camera, e.g. "front camera, turning with the robot"."""
    turning = "turning with the robot" if camera == "follow-heading" else "fixed at the start heading"
    return f"{view} camera, {turning}"


def heading(quat_wxyz: np.ndarray) -> float:
    """[rad] yaw of the body x axis of the rotation ``quat_wxyz`` (4,)."""
    return float(quat_heading(quat_wxyz))


def view_azimuth(view: str, yaw0: float) -> float:
    """[deg] azimuth of the camera's looking direction for ``view`` of a robot heading ``yaw0``."""
    check_view(view)
    looking = yaw0 + np.pi if view == "front" else yaw0 - np.pi / 2  # side: look along -left
    return float(np.degrees(np.arctan2(np.sin(looking), np.cos(looking))))


def camera_axes(azimuth: float, elevation: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit forward, right and up vectors (3,) of a camera with this azimuth and elevation."""
    az, el = np.radians(azimuth), np.radians(elevation)
    forward = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    right = np.array([np.sin(az), -np.cos(az), 0.0])
    up = np.cross(right, forward)
    return forward, right, up


def smooth_xy(xy: np.ndarray, fps: float, sigma: float = SMOOTHING) -> np.ndarray:
    """(T, k) ``xy`` low-passed in time: zero phase, and a steady walk is kept to its ends
    (the track is extended past each end by point reflection before filtering)."""
    xy = np.asarray(xy, dtype=np.float64)
    if len(xy) < 3 or sigma <= 0:
        return xy.copy()
    pad = min(len(xy) - 1, int(np.ceil(4 * sigma * fps)))
    head = 2 * xy[0] - xy[pad:0:-1]
    tail = 2 * xy[-1] - xy[-2 : -pad - 2 : -1]
    padded = np.concatenate([head, xy, tail])
    return gaussian_filter1d(padded, sigma * fps, axis=0, mode="nearest")[pad : pad + len(xy)]


def follow_azimuths(view: str, headings: np.ndarray, fps: float) -> np.ndarray:
    """(T,) [deg] unwrapped azimuths of a camera turning with ``headings`` (T,) [rad], smoothed."""
    yaw = smooth_xy(np.unwrap(np.asarray(headings, dtype=np.float64))[:, None], fps)[:, 0]
    start = view_azimuth(view, float(yaw[0]))
    return start + np.degrees(yaw - yaw[0])


def project(points: np.ndarray, azimuth: float, elevation: float, distance: float, fovy: float, aspect: float = 1.0):
    """Image coordinates (x right, y up; each in [-1, 1] when in view) of ``points`` (N, 3) relative
    to the look-at point, seen from ``distance``: two (N,) arrays."""
    forward, right, up = camera_axes(azimuth, elevation)
    depth = points @ forward + distance
    half = np.tan(np.radians(fovy) / 2)
    return (points @ right) / depth / (half * aspect), (points @ up) / depth / half


def fit_distance(
    points: np.ndarray,
    azimuth: float,
    elevation: float,
    fovy: float,
    aspect: float = 1.0,
    keep_clear: tuple[float, float] | None = LABEL_CORNER,
) -> float:
    """[m] smallest distance at which all ``points`` (N, 3), relative to the look-at point, are in view.

    ``keep_clear`` = (x0, y0): no point may fall in the image corner x > x0, y > y0 (image
    coordinates in [-1, 1]), where the frame index is drawn.
    """
    forward, right, up = camera_axes(azimuth, elevation)
    ky = np.tan(np.radians(fovy) / 2) * (1.0 - MARGIN)
    kx = ky * aspect
    depth_offset = points @ forward
    need = np.maximum(np.abs(points @ right) / kx, np.abs(points @ up) / ky) - depth_offset
    near = float(max(MIN_DISTANCE, need.max(initial=0.0)))
    if keep_clear is None:
        return near

    def clear(d: float) -> bool:
        x, y = project(points, azimuth, elevation, d, fovy, aspect)
        return not np.any((x > keep_clear[0]) & (y > keep_clear[1]))

    if clear(near):
        return near
    far = near
    while not clear(far):  # projections shrink towards the centre as the camera backs away
        far *= 1.25
    for _ in range(20):
        mid = 0.5 * (near + far)
        near, far = (near, mid) if clear(mid) else (mid, far)
    return far


def camera_track(
    times: np.ndarray,
    pelvis_xy: np.ndarray,
    points: np.ndarray,
    point_frames: np.ndarray,
    *,
    yaw0: float,
    view: str,
    fovy: float,
    fps: float,
    aspect: float = 1.0,
    headings: np.ndarray | None = None,
) -> CameraTrack:
    """Camera track of a motion.

    ``times`` (T,) [s] and ``pelvis_xy`` (T, 2) [m] per frame; ``points`` (S, P, 3) [m] world
    points that must stay in view (geom box corners, human joints) at the frames ``point_frames`` (S,).
    ``headings`` (T,) [rad]: the pelvis heading per frame, for a camera that turns with it
    (``follow-heading``); without it the camera keeps the azimuth of ``yaw0``.
    """
    if headings is None:
        azimuths = None
        sample_az = np.full(len(point_frames), view_azimuth(view, yaw0))
    else:
        azimuths = follow_azimuths(view, headings, fps)
        sample_az = azimuths[point_frames]
    rights = np.array([camera_axes(a, ELEVATION)[1] for a in sample_az])  # (S, 3)
    follow = smooth_xy(pelvis_xy, fps)
    z_low = min(0.0, float(points[..., 2].min()))
    z_high = float(points[..., 2].max())
    lookat = np.column_stack([follow, np.full(len(follow), 0.5 * (z_low + z_high))])
    rel = points - lookat[point_frames][:, None, :]
    sideways = np.einsum("spk,sk->sp", rel, rights)
    if azimuths is None:  # centre the widest extent
        lookat = lookat + 0.5 * (sideways.min() + sideways.max()) * rights[0]
    else:  # a turning camera: centre each frame, then the shift follows the camera in time
        centre = 0.5 * (sideways.min(axis=1) + sideways.max(axis=1))
        shift = np.mean(centre)
        az = np.radians(azimuths)
        lookat = lookat + shift * np.column_stack([np.sin(az), -np.cos(az), np.zeros(len(az))])
    rel = points - lookat[point_frames][:, None, :]
    distance = max(fit_distance(r, a, ELEVATION, fovy, aspect) for r, a in _by_azimuth(rel, sample_az))
    azimuth0 = float(sample_az[0]) if azimuths is None else float(azimuths[0])
    camera = "fixed" if azimuths is None else "follow-heading"
    return CameraTrack(np.asarray(times, float), lookat, distance, azimuth0, ELEVATION, azimuths, camera)


def _by_azimuth(rel: np.ndarray, azimuths: np.ndarray):
    """(points (N, 3), azimuth) groups of the sampled frames' points: one group for a fixed camera."""
    if np.ptp(azimuths) == 0.0:
        return [(rel.reshape(-1, 3), float(azimuths[0]))]
    return [(r, float(a)) for r, a in zip(rel, azimuths, strict=True)]
