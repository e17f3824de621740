"""Human-motion generators, chosen by name. Each backend module is imported only when used."""

from __future__ import annotations

import importlib
from typing import Any

from harmon.errors import UnknownNameError
from harmon.motion.generators.base import GeneratedMotion, MotionGenerator

# name -> "module:factory"; the factory takes keyword options and returns a MotionGenerator
BACKENDS: dict[str, str] = {
    "composer": "harmon.motion.generators.composer:ComposerGenerator",
    "file": "harmon.motion.generators.file:FileGenerator",
    "library": "harmon.motion.generators.library:LibraryGenerator",
}


def get_generator(name: str, **options: Any) -> MotionGenerator:
    """The generator registered as ``name``, built with ``options`` (e.g. ``library=PATH``)."""
    if name not in BACKENDS:
        raise UnknownNameError("generator", name, BACKENDS)
    module, factory = BACKENDS[name].split(":")
    return getattr(importlib.import_module(module), factory)(**options)


__all__ = ["BACKENDS", "GeneratedMotion", "MotionGenerator", "get_generator"]
