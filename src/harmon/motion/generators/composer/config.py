"""The composer's options: the output frame rate and the body's height (library options, no flags)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from harmon.errors import InputError

MIN_FPS, MAX_FPS = 5.0, 240.0  # [Hz]
MIN_HEIGHT, MAX_HEIGHT = 1.0, 2.3  # [m]


def _number_within(value: Any, low: float, high: float) -> bool:
    return (
        isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value) and low <= value <= high
    )


@dataclass(frozen=True)
class ComposerConfig:
    """The built-in composer: ``fps`` of the output, ``height`` of the body."""

    fps: float = 30.0  # [Hz] frame rate of the output
    height: float = 1.72  # [m] standing height of the body the motion is made for

    def __post_init__(self) -> None:
        if not _number_within(self.fps, MIN_FPS, MAX_FPS):
            raise InputError("composer fps", f"must be between {MIN_FPS:g} and {MAX_FPS:g} Hz, got {self.fps!r}")
        if not _number_within(self.height, MIN_HEIGHT, MAX_HEIGHT):
            raise InputError(
                "composer height", f"must be between {MIN_HEIGHT:g} and {MAX_HEIGHT:g} m, got {self.height!r}"
            )


__all__ = ["ComposerConfig"]
