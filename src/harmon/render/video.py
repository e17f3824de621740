"""Motions resampled to a video frame rate, and H.264 MP4 files that play in a browser."""

from __future__ import annotations

import contextlib
import subprocess
import tempfile
from collections.abc import Iterable
from dataclasses import replace
from pathlib import Path

import numpy as np

from harmon.errors import HarmonError, InputError
from harmon.render.config import MAX_FPS, MIN_FPS
from harmon.types import RobotMotion

CRF = 20  # x264 constant rate factor: visually clean, small files


def check_fps(fps: float) -> float:
    if not (np.isfinite(fps) and MIN_FPS <= fps <= MAX_FPS):
        raise InputError("fps", f"video frame rate must be between {MIN_FPS:g} and {MAX_FPS:g}, got {fps}")
    return float(fps)


def video_times(duration: float, fps: float) -> np.ndarray:
    """(N,) [s] frame times 0, 1/fps, ... up to ``duration``: N = floor(duration * fps) + 1."""
    n = int(np.floor(duration * fps + 1e-6)) + 1
    return np.arange(n) / fps


def _slerp(q0: np.ndarray, q1: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Row-wise spherical interpolation of unit quaternions (N, 4) wxyz with weights (N,)."""
    dot = np.sum(q0 * q1, axis=1)
    q1 = np.where(dot[:, None] < 0, -q1, q1)
    dot = np.abs(dot).clip(-1.0, 1.0)
    theta = np.arccos(dot)
    small = theta < 1e-6
    sin = np.where(small, 1.0, np.sin(theta))
    w0 = np.where(small, 1.0 - a, np.sin((1.0 - a) * theta) / sin)
    w1 = np.where(small, a, np.sin(a * theta) / sin)
    out = w0[:, None] * q0 + w1[:, None] * q1
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def resample_motion(motion: RobotMotion, fps: float) -> RobotMotion:
    """``motion`` at ``fps``: joints and root position linear, root orientation slerped in time."""
    fps = check_fps(fps)
    times = video_times(motion.duration, fps)
    s = np.clip(times * motion.fps, 0.0, motion.num_frames - 1)
    i = np.floor(s).astype(int)
    j = np.minimum(i + 1, motion.num_frames - 1)
    a = s - i

    def lerp(x: np.ndarray) -> np.ndarray:
        return (1.0 - a)[:, None] * x[i] + a[:, None] * x[j]

    return replace(
        motion,
        fps=fps,
        joint_pos=lerp(motion.joint_pos),
        root_pos=lerp(motion.root_pos),
        root_quat=_slerp(motion.root_quat[i], motion.root_quat[j], a),
    )


class EncoderError(HarmonError):
    """ffmpeg stopped before the video was complete; ``log`` is what it printed."""

    def __init__(self, path: Path, returncode: int, log: str) -> None:
        self.path = path
        self.returncode = returncode
        self.log = log
        last = log.strip().splitlines()[-1] if log.strip() else "no message"
        super().__init__(f"{path}: ffmpeg failed with exit code {returncode}: {last}")


def _ffmpeg_command(path: Path, size: tuple[int, int], fps: float) -> list[str]:
    import imageio_ffmpeg

    return [
        imageio_ffmpeg.get_ffmpeg_exe(),
        "-y", "-hide_banner", "-loglevel", "error", "-nostdin",
        "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{size[0]}x{size[1]}", "-r", f"{fps:g}", "-i", "pipe:0",
        "-an", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", str(CRF), "-preset", "veryfast",
        "-movflags", "+faststart", str(path),
    ]  # fmt: skip


def write_video(path: Path, frames: Iterable[np.ndarray], fps: float, size: tuple[int, int]) -> int:
    """Encode ``frames`` ((H, W, 3) uint8, ``size`` = (W, H)) as H.264 yuv420p MP4; returns the frame count.

    yuv420p needs even sides: an odd width or height is padded by one repeated edge pixel. ffmpeg runs in
    its own session, so Ctrl-C reaches only Harmon; if writing stops early (an error, Ctrl-C) ffmpeg is
    killed before its input closes and prints nothing. Its messages are kept and raised as
    ``EncoderError`` when it fails.
    """
    pad_w, pad_h = size[0] % 2, size[1] % 2
    even = (size[0] + pad_w, size[1] + pad_h)
    with tempfile.TemporaryFile() as log:
        proc = subprocess.Popen(
            _ffmpeg_command(path, even, fps),
            stdin=subprocess.PIPE,
            stdout=subprocess.DEVNULL,
            stderr=log,
            start_new_session=True,
        )
        assert proc.stdin is not None
        count = 0
        try:
            for frame in frames:
                if pad_w or pad_h:
                    frame = np.pad(frame, ((0, pad_h), (0, pad_w), (0, 0)), mode="edge")
                proc.stdin.write(np.ascontiguousarray(frame, dtype=np.uint8).tobytes())
                count += 1
        except BrokenPipeError:
            pass  # ffmpeg stopped early: its exit code and log below say why
        except BaseException:
            proc.kill()  # before its input closes, so a half-sent frame is never reported
            raise
        finally:
            with contextlib.suppress(BrokenPipeError):
                proc.stdin.close()
            returncode = proc.wait()
        if returncode != 0:
            log.seek(0)
            raise EncoderError(path, returncode, log.read().decode(errors="replace"))
    return count
