"""``ExportConfig``: what ``harmon export`` writes, declared once (flags, ``--help``, validation and
``config.json`` come from its fields, see :mod:`harmon.configs`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from harmon.choices import ExportFormat
from harmon.configs import REQUIRED, check_fields, option

MotionSource = Literal["motion", "sim"]
MIN_FPS, MAX_FPS = 1.0, 1000.0  # [Hz] export rates accepted


@dataclass(frozen=True)
class ExportConfig:
    """Options of an export; ``harmon export`` writes them to ``config.json`` beside the files."""

    format: ExportFormat = option(
        REQUIRED,
        help="Trainer format: mjlab, beyondmimic (also unitree-csv), holosoma, protomotions, sonic, gmr or csv"
        " (docs/export.md has a table per format).",
    )
    fps: float | None = option(
        None,
        help="Frame rate of the exported clips [Hz]; positions are interpolated, rotations slerped (default: the"
        " format's own rate: mjlab, holosoma and sonic 50, beyondmimic 30, the others the motion's).",
        metavar="HZ",
        low=MIN_FPS,
        high=MAX_FPS,
        unit="Hz",
    )
    source: MotionSource = option(
        "motion",
        help="motion: the kinematic motion DIR/motion.npz; sim: the motion as MuJoCo simulated it,"
        " DIR/execute/sim/motion.npz (written by harmon execute --sim).",
    )

    def __post_init__(self) -> None:
        check_fields(self)  # an unknown format or source, a rate out of range: refused before any work


__all__ = ["MAX_FPS", "MIN_FPS", "ExportConfig", "MotionSource"]
