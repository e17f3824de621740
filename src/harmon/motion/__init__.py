"""Human motion: the skeleton's canonical frame, importers and generators."""

from harmon.motion.canonical import canonicalize
from harmon.motion.importers import FORMATS, detect_format, load_motion

__all__ = ["FORMATS", "canonicalize", "detect_format", "load_motion"]
