"""Human-motion generators, chosen by name. Each backend module is imported only when used."""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from harmon.lazy import lazy_exports
from harmon.motion.generators.config import CONFIGS, config_name, generator_config
from harmon.registry import Registry

if TYPE_CHECKING:
    from harmon.motion.generators.base import GeneratedMotion, MotionGenerator

__getattr__ = lazy_exports(
    __name__, {"GeneratedMotion": "harmon.motion.generators.base", "MotionGenerator": "harmon.motion.generators.base"}
)

# name -> "module:class"; the class takes its config (harmon.motion.generators.config.CONFIGS, same name)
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
LEARNED = ("mdm", "momask")  # generators that report their sampling steps


def get_generator(name: str, **options: Any) -> MotionGenerator:
    """The generator registered as ``name``, built with keyword ``options`` (e.g. ``library=PATH``);
    an option it does not take is refused."""
    return make_generator(generator_config(name, options))


def make_generator(config: Any, progress: Callable[[int, int], None] | None = None) -> MotionGenerator:
    """The generator of ``config`` (one of :data:`CONFIGS`); ``progress(done, total)``: a learned
    prior's sampling steps."""
    name = config_name(config)
    if progress is not None and name in LEARNED:
        return BACKENDS.create(name, config, progress=progress)
    return BACKENDS.create(name, config)


def shared_generator(config: Any) -> MotionGenerator:
    """Like :func:`make_generator`, but the process keeps the last two it built and hands them out again.

    For callers that run many texts through one configuration (``harmon eval``): a learned prior
    loads its checkpoint once, not once per text. ``config`` is a frozen config, so hashable.
    """
    return _shared(config)


@functools.lru_cache(maxsize=2)
def _shared(config: Any) -> MotionGenerator:
    return make_generator(config)


__all__ = [
    "BACKENDS",
    "CONFIGS",
    "GeneratedMotion",
    "MotionGenerator",
    "generator_config",
    "get_generator",
    "make_generator",
    "shared_generator",
]
