"""Human-motion generators, chosen by name. Each backend module is imported only when used."""

from __future__ import annotations

import functools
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


def shared_generator(name: str, **options: Any) -> MotionGenerator:
    """Like :func:`get_generator`, but the process keeps the last two it built and hands them out again.

    For callers that run many texts through one configuration (``harmon eval``): a learned prior
    loads its checkpoint once, not once per text. ``options`` must be hashable values (paths,
    numbers, strings).
    """
    return _shared(name, tuple(sorted(options.items())))


@functools.lru_cache(maxsize=2)
def _shared(name: str, options: tuple[tuple[str, Any], ...]) -> MotionGenerator:
    return get_generator(name, **dict(options))


__all__ = ["BACKENDS", "GeneratedMotion", "MotionGenerator", "get_generator", "shared_generator"]
