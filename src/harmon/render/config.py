"""What ``harmon render`` draws: how many frames and where, the image size, the camera, the video."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from harmon.configs import When, check_fields, option

MIN_SIZE, MAX_SIZE = 32, 2048  # [px] image side
DEFAULT_SIZE = 480  # [px] image side of the renders ``harmon generate`` writes
MIN_FPS, MAX_FPS = 1.0, 240.0  # [Hz] video frame rates
MAX_FRAMES = 64  # sampled frames in frames.png and frames/ (an 8 x 8 grid)
HUMAN_FILE = "human_motion.npy"  # the human joints beside a motion
PLAN_FILE = "plan.json"  # the generator's plan beside a motion

Sampling = Literal["action", "equal"]
View = Literal["front", "side"]
Camera = Literal["fixed", "follow-heading"]


@dataclass(frozen=True)
class RenderConfig:
    """The render files of a motion: video.mp4, frames.png, frames/ (see :func:`harmon.render.render_motion`)."""

    frames: int = option(
        4,
        help="Sampled frames in frames.png and frames/ (see --sampling), at most the motion's frames.",
        low=1,
        high=MAX_FRAMES,
    )
    sampling: Sampling = option(
        "action",
        help=f"action: at the actions of {PLAN_FILE} beside the motion (else at peaks of joint motion); "
        "equal: equally spaced, first and last included.",
    )
    size: int = option(
        DEFAULT_SIZE, help="Image side in pixels (square images).", low=MIN_SIZE, high=MAX_SIZE, unit="pixels"
    )
    view: View = option(
        "front", help="front: facing the robot (its red left arm on the image's right); side: from the robot's left."
    )
    camera: Camera = option(
        "fixed", help="fixed: the camera keeps the start heading; follow-heading: it turns with the robot."
    )
    fps: float = option(
        30.0,
        help="Video frame rate; the motion is resampled to it.",
        metavar="HZ",
        low=MIN_FPS,
        high=MAX_FPS,
        when=When("video", (True,), text="with a video (not with --no-video)"),
    )
    with_human: bool = option(
        False,
        help=f"Draw the human motion ({HUMAN_FILE} beside the input motion) as a capsule figure 1 m beside the "
        "robot, on the image's left.",
    )
    human: Path | None = option(
        None,
        help=f"Human joints file to draw beside the robot: (T, 22, 3) metres, z up, at the motion's frame rate, "
        f"like {HUMAN_FILE}.",
        reads=True,
    )
    video: bool = option(True, help="Write video.mp4.", flag="--video/--no-video")

    def __post_init__(self) -> None:
        check_fields(self)

    def drawing(self) -> dict[str, Any]:
        """The keyword options of :func:`harmon.render.render_motion` this config sets."""
        names = ("frames", "size", "view", "camera", "fps", "video", "sampling")
        return {name: getattr(self, name) for name in names}


__all__ = ["DEFAULT_SIZE", "MAX_FPS", "MAX_FRAMES", "MAX_SIZE", "MIN_FPS", "MIN_SIZE", "RenderConfig"]
