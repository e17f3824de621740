"""``render_motion``: the render files of one motion in a folder.

Files written into ``out_dir`` (anything else there is left alone):

- ``video.mp4``: the motion at ``fps`` (H.264, yuv420p, plays in a browser);
- ``frames.png``: ``frames`` equally spaced frames in one grid, each labelled in red, upper right,
  with its motion frame index;
- ``frames/frame_XX.png``: the same frames one by one (XX = 00, 01, ... sample number), labelled too;
- ``render.json``: the motion frame index and time of each frame, the settings and the timings.
"""

from __future__ import annotations

import json
import logging
import shutil
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from harmon.errors import InputError
from harmon.io.atomic import atomic_output_dir, temporary_dir, uninterrupted
from harmon.io.outdir import clean_stale
from harmon.render.camera import CameraTrack, check_view
from harmon.render.grid import label_frame, make_grid, sample_frame_indices, save_png
from harmon.render.human import human_joints_at, human_offset
from harmon.render.scene import MotionRenderer, check_size
from harmon.render.video import check_fps, resample_motion, video_times, write_video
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


def _video_frames(
    renderer: MotionRenderer, motion: RobotMotion, fps: float, human: HumanMotion | None, track: CameraTrack
) -> Iterator[np.ndarray]:
    video = resample_motion(motion, fps)
    qpos = renderer.qpos(video, np.arange(video.num_frames))
    offset = human_offset(track.azimuth)
    for k, q in enumerate(qpos):
        t = k / fps
        joints = human_joints_at(human, t) + offset if human is not None else None
        yield renderer.render_qpos(q, track.at(t), joints)


def render_motion(
    motion: RobotMotion,
    out_dir: Path | str,
    *,
    frames: int = 4,
    size: int = 480,
    view: str = "front",
    fps: float = 30.0,
    human: HumanMotion | None = None,
    video: bool = True,
    renderer: MotionRenderer | None = None,
    progress: Progress | None = None,
) -> RenderResult:
    """Render ``motion`` into ``out_dir`` (created if needed); see the module docstring for the files.

    Pass a ``renderer`` of the same ``size`` to reuse its model and GL context across calls;
    ``progress(done, total)`` is called after each rendered frame.
    """
    check_view(view)
    check_size(size)
    fps = check_fps(fps) if video else float(fps)
    indices = sample_frame_indices(motion.num_frames, frames)
    if renderer is not None and renderer.size != size:
        raise InputError("renderer", f"renders {renderer.size} px images, {size} px were asked for")
    out_dir = Path(out_dir)
    (out_dir / FRAMES_DIR).mkdir(parents=True, exist_ok=True)
    for stale in (out_dir / FRAMES_DIR).glob("frame_*.png"):
        stale.unlink()
    seconds: dict[str, float] = {}
    start = time.perf_counter()
    own = renderer is None
    renderer = renderer or MotionRenderer(motion.robot, size=size)
    seconds["build"] = time.perf_counter() - start
    n_video = len(video_times(motion.duration, fps)) if video else 0
    total, done = len(indices) + n_video, 0
    try:
        stamp = time.perf_counter()
        track = renderer.camera_track(motion, view=view, human=human)
        images, paths = [], []
        for k, index in enumerate(indices):
            image = label_frame(renderer.render_frame(motion, index, human=human, track=track), str(index))
            images.append(image)
            paths.append(save_png(image, out_dir / FRAMES_DIR / frame_name(k)))
            done += 1
            if progress:
                progress(done, total)
        grid = save_png(make_grid(images), out_dir / GRID_FILE)
        seconds["frames"] = time.perf_counter() - stamp
        video_path, written = None, 0
        if video:
            stamp = time.perf_counter()
            video_path = out_dir / VIDEO_FILE

            def counted() -> Iterator[np.ndarray]:
                nonlocal done
                for image in _video_frames(renderer, motion, fps, human, track):
                    yield image
                    done += 1
                    if progress:
                        progress(done, total)

            written = write_video(video_path, counted(), fps, (size, size))
            seconds["video"] = time.perf_counter() - stamp
    finally:
        if own:
            renderer.close()
    seconds["total"] = time.perf_counter() - start
    result = RenderResult(out_dir, grid, tuple(paths), tuple(indices), video_path, written, fps, seconds)
    _write_info(result, motion, size, view, human is not None)
    log.info("rendered %d frames and %d video frames in %.2f s", len(indices), written, seconds["total"])
    return result


def _write_info(result: RenderResult, motion: RobotMotion, size: int, view: str, with_human: bool) -> None:
    info = {"robot": motion.robot, "view": view, "size": size, "with_human": with_human, **result.summary()}
    info["frames"] = [
        {"file": f"{FRAMES_DIR}/{p.name}", "motion_frame": i, "time": round(i / motion.fps, 6)}
        for p, i in zip(result.frames, result.frame_indices, strict=True)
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
