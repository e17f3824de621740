"""Human-motion generators, chosen by name. Each backend module is imported only when used."""

from __future__ import annotations

from typing import Any

from harmon.motion.generators.base import GeneratedMotion, MotionGenerator
from harmon.registry import Registry

# name -> "module:factory"; the factory takes keyword options and returns a MotionGenerator
BACKENDS: Registry[MotionGenerator] = Registry(
    "generator",
    {
        "composer": "harmon.motion.generators.composer:ComposerGenerator",
        "file": "harmon.motion.generators.file:FileGenerator",
        "library": "harmon.motion.generators.library:LibraryGenerator",
        "mdm": "harmon.motion.generators.learned.mdm:MdmGenerator",
        "momask": "harmon.motion.generators.learned.momask:MomaskGenerator",
    },
)


def get_generator(name: str, **options: Any) -> MotionGenerator:
    """The generator registered as ``name``, built with ``options`` (e.g. ``library=PATH``)."""
    return BACKENDS.create(name, **options)


__all__ = ["BACKENDS", "GeneratedMotion", "MotionGenerator", "get_generator"]
