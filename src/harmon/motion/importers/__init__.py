"""Human-motion importers, one module per format, and :func:`load_motion` choosing among them.

Every importer returns a canonical :class:`~harmon.types.HumanMotion` (z up, metres, facing +x at
frame 0, pelvis over the origin, floor at z = 0) and raises a one-line
:class:`~harmon.errors.MotionFormatError` / :class:`~harmon.errors.InputError` on bad input.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.lazy import lazy_exports

if TYPE_CHECKING:
    from harmon.motion.importers.config import MAX_FPS, MIN_FPS, ImportConfig
    from harmon.motion.importers.loading import FORMATS, IMPORTERS, OPTIONS, check_options, detect_format, load_motion

_EXPORTS = {
    **dict.fromkeys(
        ("FORMATS", "IMPORTERS", "OPTIONS", "check_options", "detect_format", "load_motion"),
        "harmon.motion.importers.loading",
    ),
    **dict.fromkeys(("MAX_FPS", "MIN_FPS", "ImportConfig"), "harmon.motion.importers.config"),
}
__getattr__ = lazy_exports(__name__, _EXPORTS)

__all__ = [
    "FORMATS",
    "IMPORTERS",
    "MAX_FPS",
    "MIN_FPS",
    "OPTIONS",
    "ImportConfig",
    "check_options",
    "detect_format",
    "load_motion",
]
