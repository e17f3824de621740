"""A reusable offscreen renderer of robot motions: builds the MuJoCo model and GL context once.

Offscreen OpenGL comes from ``MUJOCO_GL`` (``egl`` unless the user set it; ``osmesa`` also works);
with EGL a GPU is used where one is present, Mesa's CPU rasteriser otherwise.
"""

from __future__ import annotations

import logging

import numpy as np

from harmon.errors import InputError, MissingDependencyError
from harmon.geometry import quat_heading
from harmon.render.camera import (
    CameraPose,
    CameraTrack,
    camera_track,
    check_camera,
    check_view,
    follow_azimuths,
    heading,
    view_azimuth,
)
from harmon.render.config import DEFAULT_SIZE, MAX_SIZE, MIN_SIZE
from harmon.render.human import draw_human, human_joints_at, human_offset
from harmon.robots.model import RobotModel
from harmon.robots.mujoco_model import (
    RENDER_TRIANGLES,
    VISUAL_GROUP,
    build_model,
    ensure_offscreen_gl,
    joint_qpos_addresses,
    mujoco,
    qpos_from_motion,
)
from harmon.types import HumanMotion, RobotMotion

log = logging.getLogger(__name__)

FRAMING_SAMPLES = 60  # frames of a motion examined to fit the camera distance


def check_size(size: int) -> int:
    if not MIN_SIZE <= size <= MAX_SIZE:
        raise InputError("size", f"image size must be between {MIN_SIZE} and {MAX_SIZE} pixels, got {size}")
    return int(size)


class MotionRenderer:
    """Renders frames of ``RobotMotion`` values of one robot as (size, size, 3) uint8 RGB arrays.

    Reuse one instance for many frames and motions; ``close()`` frees the GL context.
    """

    def __init__(
        self,
        robot: RobotModel,
        *,
        size: int = DEFAULT_SIZE,
        triangles: int | None = RENDER_TRIANGLES,
        model: mujoco.MjModel | None = None,
    ):
        self.robot = robot
        self.size = check_size(size)
        # ``model``: a render model of this robot built before (renderers of a pool share one)
        self.model = model if model is not None else build_model(self.robot, triangles=triangles)
        self.model.vis.global_.offwidth = max(self.size, self.model.vis.global_.offwidth)
        self.model.vis.global_.offheight = max(self.size, self.model.vis.global_.offheight)
        self.data = mujoco.MjData(self.model)
        backend = ensure_offscreen_gl()
        try:
            self.renderer = mujoco.Renderer(self.model, self.size, self.size)
        except Exception as exc:  # mujoco raises FatalError / RuntimeError without a usable GL
            raise MissingDependencyError(
                "offscreen rendering",
                f"a working OpenGL backend (MUJOCO_GL={backend}; egl or osmesa need Mesa's libEGL or "
                f"libOSMesa, e.g. apt-get install libegl1 libosmesa6); got: {exc}",
            ) from exc
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = 0
        self.option.geomgroup[0] = 1  # floor
        self.option.geomgroup[VISUAL_GROUP] = 1
        self._addresses: dict[tuple[str, ...], np.ndarray] = {}
        visual = np.flatnonzero(self.model.geom_group == VISUAL_GROUP)
        self._framing_geoms = visual  # (G,) geoms whose boxes must stay in view
        self._box = self._box_corners(visual)  # (G, 8, 3) [m] box corners in geom frames

    # ---- configurations --------------------------------------------------------------------
    def _box_corners(self, geoms: np.ndarray) -> np.ndarray:
        aabb = self.model.geom_aabb[geoms]  # (G, 6) centre, half sizes in the geom frame
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
        return aabb[:, None, :3] + signs[None] * aabb[:, None, 3:]

    def qpos(self, motion: RobotMotion, frames: np.ndarray | int) -> np.ndarray:
        """(n, nq) or (nq,) MuJoCo configurations of ``motion`` at ``frames``."""
        if motion.robot != self.robot.spec.name:
            raise InputError("motion", f"is for robot {motion.robot!r}, this renderer draws {self.robot.spec.name!r}")
        addr = self._addresses.get(motion.joint_names)
        if addr is None:
            addr = self._addresses[motion.joint_names] = joint_qpos_addresses(self.model, motion.joint_names)
        return qpos_from_motion(self.model, motion, frames, addresses=addr)

    def _pose(self, qpos: np.ndarray) -> None:
        self.data.qpos[:] = qpos
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)  # light directions (world lights too)

    # ---- camera ------------------------------------------------------------------------------
    def camera_track(
        self,
        motion: RobotMotion,
        *,
        view: str = "front",
        human: HumanMotion | None = None,
        camera: str = "fixed",
    ) -> CameraTrack:
        """Camera placements for every frame of ``motion`` (and the human figure, if drawn);
        ``camera`` fixed (azimuth of the frame-0 heading) or follow-heading (turns with the robot)."""
        check_view(view)
        check_camera(camera)
        n = motion.num_frames
        sample = np.unique(np.linspace(0, n - 1, min(n, FRAMING_SAMPLES)).round().astype(int))
        yaw0 = heading(motion.root_quat[0])
        headings = np.asarray(quat_heading(motion.root_quat)) if camera == "follow-heading" else None
        azimuths = follow_azimuths(view, headings, motion.fps) if headings is not None else None
        pts = []
        for t, q in zip(sample, self.qpos(motion, sample), strict=True):
            shift = human_offset(view_azimuth(view, yaw0) if azimuths is None else azimuths[t])
            self._pose(q)
            g = self._framing_geoms
            world = np.einsum("gij,gkj->gki", self.data.geom_xmat[g].reshape(-1, 3, 3), self._box)
            frame_pts = (world + self.data.geom_xpos[g][:, None, :]).reshape(-1, 3)
            if human is not None:
                body = human_joints_at(human, t / motion.fps) + shift
                frame_pts = np.concatenate([frame_pts, body + [0.0, 0.0, 0.12], body - [0.0, 0.0, 0.05]])
            pts.append(frame_pts)
        times = np.arange(n) / motion.fps
        fovy = float(self.model.vis.global_.fovy)
        return camera_track(
            times,
            motion.root_pos[:, :2],
            np.stack(pts),
            sample,
            yaw0=yaw0,
            view=view,
            fovy=fovy,
            fps=motion.fps,
            headings=headings,
        )

    # ---- drawing ----------------------------------------------------------------------------
    def render_qpos(self, qpos: np.ndarray, pose: CameraPose, human_joints: np.ndarray | None = None) -> np.ndarray:
        """(size, size, 3) uint8 image of configuration ``qpos`` (nq,) seen from ``pose``."""
        self._pose(qpos)
        self.camera.lookat[:] = pose.lookat
        self.camera.distance = pose.distance
        self.camera.azimuth = pose.azimuth
        self.camera.elevation = pose.elevation
        self.renderer.update_scene(self.data, self.camera, self.option)
        if human_joints is not None:
            draw_human(self.renderer.scene, human_joints)
        return self.renderer.render()

    def render_frame(
        self,
        motion: RobotMotion,
        frame: int,
        *,
        view: str = "front",
        human: HumanMotion | None = None,
        track: CameraTrack | None = None,
    ) -> np.ndarray:
        """(size, size, 3) uint8 image of ``motion`` at ``frame``; pass ``track`` to reuse a camera track."""
        track = track or self.camera_track(motion, view=view, human=human)
        t = frame / motion.fps
        joints = None
        if human is not None:
            joints = human_joints_at(human, t) + human_offset(track.azimuth_at(t))
        return self.render_qpos(self.qpos(motion, frame), track.at(t), joints)

    def close(self) -> None:
        renderer = getattr(self, "renderer", None)
        if renderer is not None:
            renderer.close()
            self.renderer = None

    def __enter__(self) -> MotionRenderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
