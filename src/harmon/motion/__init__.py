"""Human motion: the skeleton's canonical frame, importers and generators."""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.lazy import lazy_exports

if TYPE_CHECKING:
    from harmon.motion.canonical import canonicalize
    from harmon.motion.importers import FORMATS, detect_format, load_motion

_EXPORTS = {
    "canonicalize": "harmon.motion.canonical",
    "FORMATS": "harmon.motion.importers",
    "detect_format": "harmon.motion.importers",
    "load_motion": "harmon.motion.importers",
}
__getattr__ = lazy_exports(__name__, _EXPORTS)

__all__ = ["FORMATS", "canonicalize", "detect_format", "load_motion"]
