"""``render_motion``: the render files of one motion in a folder.

Files written into ``out_dir`` (anything else there is left alone):

- ``video.mp4``: the motion at ``fps`` (H.264, yuv420p, plays in a browser);
- ``frames.png``: ``frames`` sampled frames in one grid (where the action is, or equally spaced:
  ``harmon.render.keyframes``), each labelled in red, upper right, with its motion frame index,
  and a caption naming the camera and how the frames were chosen;
- ``frames/frame_XX.png``: the same frames one by one (XX = 00, 01, ... sample number), labelled too;
- ``render.json``: the motion frame index, time and reason of each frame, the settings and the timings.
"""

from __future__ import annotations

import json
import logging
import shutil
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from harmon.errors import InputError
from harmon.io.atomic import atomic_output_dir, discard, temporary_dir, uninterrupted
from harmon.io.outdir import clean_stale
from harmon.render.camera import CameraTrack, check_camera, check_view, describe
from harmon.render.grid import label_frame, make_grid, save_png
from harmon.render.human import human_joints_at, human_offset
from harmon.render.keyframes import Keyframes, check_sampling, select_frames
from harmon.render.pool import RenderPool, shared_pool
from harmon.render.scene import DEFAULT_SIZE, MotionRenderer, check_size
from harmon.render.video import check_fps, resample_motion, video_times, write_video
from harmon.robots.model import RobotModel
from harmon.types import HumanMotion, RobotMotion

log = logging.getLogger(__name__)

VIDEO_FILE = "video.mp4"
GRID_FILE = "frames.png"
FRAMES_DIR = "frames"
INFO_FILE = "render.json"
OUTPUT_NAMES: tuple[str, ...] = (VIDEO_FILE, GRID_FILE, FRAMES_DIR, INFO_FILE)

Progress = Callable[[int, int], None]  # (frames done, frames in all)


@dataclass(frozen=True)
class RenderResult:
    """What :func:`render_motion` wrote and how long it took."""

    out_dir: Path
    grid: Path
    frames: tuple[Path, ...]  # frames/frame_XX.png in sample order
    frame_indices: tuple[int, ...]  # motion frame index of each sample
    video: Path | None
    video_frames: int  # frames in video.mp4 (0 without video)
    fps: float  # [Hz] video frame rate
    seconds: dict[str, float] = field(default_factory=dict)  # stage -> [s]: build, frames, video, total

    def summary(self) -> dict:
        """JSON-ready facts for a run report (paths relative to ``out_dir``)."""
        return {
            "grid": self.grid.name,
            "frames": [f"{FRAMES_DIR}/{p.name}" for p in self.frames],
            "frame_indices": list(self.frame_indices),
            "video": self.video.name if self.video else None,
            "video_frames": self.video_frames,
            "video_fps": self.fps if self.video else None,
            "seconds": {k: round(v, 4) for k, v in self.seconds.items()},
        }


def frame_name(k: int) -> str:
    return f"frame_{k:02d}.png"


class _Direct:
    """Frames drawn by one renderer in the calling thread (the interface of ``RenderPool``)."""

    def __init__(self, renderer: MotionRenderer) -> None:
        self.renderer = renderer

    def call(self, job: Callable[[MotionRenderer], Any]) -> Any:
        return job(self.renderer)

    def map(self, jobs: Iterable[Callable[[MotionRenderer], Any]]) -> Iterator[Any]:
        return (job(self.renderer) for job in jobs)

    def warm(self) -> None:
        return None


def _drawer(robot: RobotModel, size: int, renderer: MotionRenderer | None, workers: int | None) -> _Direct | RenderPool:
    if renderer is not None:
        return _Direct(renderer)
    if workers == 1:
        return _Direct(MotionRenderer(robot, size=size))
    if workers is None:
        return shared_pool(robot, size)
    return RenderPool(robot, size, workers)


def _frame_job(qpos: np.ndarray, pose: Any, joints: np.ndarray | None) -> Callable[[MotionRenderer], np.ndarray]:
    return lambda r: r.render_qpos(qpos, pose, joints)


def _same_time_video_frame(index: int, motion_fps: float, fps: float, n_video: int) -> int | None:
    """The video frame shown at the time of motion frame ``index``, when one falls exactly on it."""
    j = index * fps / motion_fps
    k = int(round(j))
    return k if abs(j - k) < 1e-6 and k < n_video else None


@dataclass
class _Drawing:
    """One render: the drawer, the camera track, the sampled frames' images as they come, the progress."""

    draw: _Direct | RenderPool
    track: CameraTrack
    human: HumanMotion | None
    progress: Progress | None
    total: int = 0  # frames to draw in all (video and stills)
    done: int = 0
    images: dict[int, np.ndarray] = field(default_factory=dict)  # sample number -> image

    def _step(self) -> None:
        self.done += 1
        if self.progress:
            self.progress(self.done, self.total)

    def jobs(self, motion: RobotMotion, frames: np.ndarray) -> list[Callable[[MotionRenderer], np.ndarray]]:
        """One drawing job per frame index of ``motion`` (times ``frames / motion.fps``)."""
        qpos = self.draw.call(lambda r: r.qpos(motion, frames))
        jobs = []
        for q, k in zip(qpos, frames, strict=True):
            t = float(k) / motion.fps
            human = self.human
            joints = human_joints_at(human, t) + human_offset(self.track.azimuth_at(t)) if human is not None else None
            jobs.append(_frame_job(q, self.track.at(t), joints))
        return jobs

    def video(self, motion: RobotMotion, path: Path, fps: float, size: int, grab: dict[int, list[int]]) -> int:
        """``motion`` resampled to ``fps`` into ``path``; the video frames in ``grab`` (video frame ->
        sample numbers) are kept as those samples' images. The number of video frames written."""
        resampled = resample_motion(motion, fps)
        jobs = self.jobs(resampled, np.arange(resampled.num_frames))

        def counted() -> Iterator[np.ndarray]:
            for j, image in enumerate(self.draw.map(jobs)):
                for k in grab.get(j, ()):
                    self.images[k] = image
                yield image
                self._step()

        return write_video(path, counted(), fps, (size, size))

    def stills(self, motion: RobotMotion, samples: list[int], indices: list[int]) -> None:
        """The images of ``samples`` (sample numbers) at their motion frames ``indices``."""
        if not samples:
            return
        for k, image in zip(samples, self.draw.map(self.jobs(motion, np.array(indices))), strict=True):
            self.images[k] = image
            self._step()


def _checked(view: str, camera: str, size: int, sampling: str, fps: float, video: bool) -> float:
    """Refuse a bad option before anything is drawn; the video frame rate [Hz]."""
    check_view(view)
    check_camera(camera)
    check_size(size)
    check_sampling(sampling)
    return check_fps(fps) if video else float(fps)


def _from_video(
    indices: list[int], motion_fps: float, fps: float, n_video: int
) -> tuple[dict[int, list[int]], list[int]]:
    """Which samples the video shows at their exact time (video frame -> sample numbers), and the rest."""
    shared = [_same_time_video_frame(i, motion_fps, fps, n_video) if n_video else None for i in indices]
    grab: dict[int, list[int]] = {}
    for k, j in enumerate(shared):
        if j is not None:
            grab.setdefault(j, []).append(k)
    return grab, [k for k, j in enumerate(shared) if j is None]


def _fresh_frames_dir(out_dir: Path | str) -> Path:
    """``out_dir`` with an empty ``frames/`` (earlier frame files removed)."""
    out_dir = Path(out_dir)
    (out_dir / FRAMES_DIR).mkdir(parents=True, exist_ok=True)
    for stale in (out_dir / FRAMES_DIR).glob("frame_*.png"):
        stale.unlink()
    return out_dir


def _save_frames(out_dir: Path, images: list[np.ndarray], indices: list[int], caption: str) -> tuple[list[Path], Path]:
    """``frames/frame_XX.png`` and ``frames.png`` of the sampled ``images``, each labelled with its index."""
    labelled = [label_frame(image, str(i)) for image, i in zip(images, indices, strict=True)]
    paths = [save_png(im, out_dir / FRAMES_DIR / frame_name(k)) for k, im in enumerate(labelled)]
    return paths, save_png(make_grid(labelled, caption=caption), out_dir / GRID_FILE)


def _release(draw: _Direct | RenderPool, renderer: MotionRenderer | None, workers: int | None) -> None:
    """Close what this render made: its own renderer, its private pool (never the shared one)."""
    if isinstance(draw, _Direct) and draw.renderer is not renderer:
        draw.renderer.close()
    elif isinstance(draw, RenderPool) and workers is not None:
        draw.close()


def render_motion(
    motion: RobotMotion,
    out_dir: Path | str,
    *,
    robot: RobotModel,
    frames: int = 4,
    size: int = DEFAULT_SIZE,
    view: str = "front",
    camera: str = "fixed",
    fps: float = 30.0,
    human: HumanMotion | None = None,
    video: bool = True,
    renderer: MotionRenderer | None = None,
    progress: Progress | None = None,
    sampling: str = "action",
    plan: dict[str, Any] | None = None,
    workers: int | None = None,
) -> RenderResult:
    """Render ``motion`` of ``robot`` into ``out_dir`` (created if needed); the files: see the module docstring.

    ``sampling`` "action" puts the ``frames`` sampled frames where the motion happens (the times of
    ``plan``'s actions, else the peaks of joint motion), "equal" at equal intervals. ``camera``
    "fixed" or "follow-heading" (turns with the robot). Frames are drawn by the process-wide pool
    of render threads (``workers`` threads of a private pool when given; 1: one renderer here);
    pass a ``renderer`` of the same ``size`` to draw in this thread with it instead.
    ``progress(done, total)`` is called after each rendered frame.
    """
    fps = _checked(view, camera, size, sampling, fps, video)
    keys = select_frames(motion, frames, sampling=sampling, plan=plan, robot=robot)
    indices = list(keys.indices)
    if renderer is not None and renderer.size != size:
        raise InputError("renderer", f"renders {renderer.size} px images, {size} px were asked for")
    out_dir = _fresh_frames_dir(out_dir)
    start = time.perf_counter()
    draw = _drawer(robot, size, renderer, workers)
    try:
        draw.warm()  # every render thread sets up its renderer at once (kept for later renders)
        track = draw.call(lambda r: r.camera_track(motion, view=view, human=human, camera=camera))
        seconds = {"build": time.perf_counter() - start}
        n_video = len(video_times(motion.duration, fps)) if video else 0
        grab, rest = _from_video(indices, motion.fps, fps, n_video)
        drawing = _Drawing(draw, track, human, progress, total=len(rest) + n_video)
        video_path, written, stamp = (out_dir / VIDEO_FILE if video else None), 0, time.perf_counter()
        if video_path is not None:
            written = drawing.video(motion, video_path, fps, size, grab)
            seconds["video"] = time.perf_counter() - stamp
        stamp = time.perf_counter()
        drawing.stills(motion, rest, [indices[k] for k in rest])
        caption = f"{describe(view, camera)}; frames {SOURCE_TEXT[keys.source]}"
        paths, grid = _save_frames(out_dir, [drawing.images[k] for k in range(len(indices))], indices, caption)
        seconds["frames"] = time.perf_counter() - stamp
    finally:
        _release(draw, renderer, workers)
    seconds["total"] = time.perf_counter() - start
    result = RenderResult(out_dir, grid, tuple(paths), tuple(indices), video_path, written, fps, seconds)
    _write_info(result, motion, size, view, camera, keys, human is not None)
    log.info("rendered %d frames and %d video frames in %.2f s", len(indices), written, seconds["total"])
    return result


SOURCE_TEXT = {"plan": "at the plan's actions", "joint-peaks": "at peaks of joint motion", "equal": "equally spaced"}


def _write_info(
    result: RenderResult, motion: RobotMotion, size: int, view: str, camera: str, keys: Keyframes, with_human: bool
) -> None:
    info = {
        "robot": motion.robot,
        "view": view,
        "camera": camera,
        "size": size,
        "with_human": with_human,
        "sampling": keys.sampling,
        "frame_source": keys.source,
        **result.summary(),
    }
    info["frames"] = [
        {"file": f"{FRAMES_DIR}/{p.name}", "motion_frame": i, "time": round(i / motion.fps, 6), "reason": why}
        for p, i, why in zip(result.frames, result.frame_indices, keys.reasons, strict=True)
    ]
    (result.out_dir / INFO_FILE).write_text(json.dumps(info, indent=2) + "\n")


def render_to_folder(motion: RobotMotion, out: Path | str, **options) -> RenderResult:
    """:func:`render_motion` into ``out`` so that nothing is ever half-written.

    A new ``out`` appears whole (:func:`atomic_output_dir`). An existing folder (e.g. the one holding
    ``motion.npz``) keeps everything else: the render files are made in a temporary folder beside it
    and only they are moved in, each replacing its previous version.
    """
    out = Path(out)
    if not out.exists():
        with atomic_output_dir(out) as tmp:
            result = render_motion(motion, tmp, **options)
        return _moved(result, out)
    if not out.is_dir():
        raise InputError(str(out), "exists and is not a folder")
    clean_stale(out)
    staging = temporary_dir(out, "render")
    try:
        result = render_motion(motion, staging, **options)
        with uninterrupted():
            for name in OUTPUT_NAMES:
                new, old = staging / name, out / name
                if not new.exists():
                    continue
                if old.exists():
                    trash = staging / f".old-{name}"
                    old.rename(trash)
                new.rename(old)
    except BaseException:
        discard(staging)
        raise
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return _moved(result, out)


def _moved(result: RenderResult, out: Path) -> RenderResult:
    """``result`` with its paths pointing into ``out``."""

    def move(p: Path) -> Path:
        return out / p.relative_to(result.out_dir)

    return RenderResult(
        out_dir=out,
        grid=move(result.grid),
        frames=tuple(move(p) for p in result.frames),
        frame_indices=result.frame_indices,
        video=move(result.video) if result.video else None,
        video_frames=result.video_frames,
        fps=result.fps,
        seconds=dict(result.seconds),
    )
