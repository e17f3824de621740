"""Which generator makes the human motion, and each generator's config, by name.

A generator is registered twice, by the same name: its class in
:data:`harmon.motion.generators.BACKENDS` and its config class in :data:`CONFIGS`. The command line
offers each config's options with ``--generator NAME``; :func:`generator_config` turns keyword
options into that config, refusing an option the generator does not take.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from harmon.choices import GeneratorName
from harmon.configs import check_fields, config_from, option
from harmon.errors import InputError
from harmon.limits import MAX_DURATION_S, MIN_DURATION_S
from harmon.registry import Registry

# name -> "module:ConfigClass", one per generator of BACKENDS
CONFIGS: Registry[type] = Registry(
    "generator",
    {
        "composer": "harmon.motion.generators.composer.config:ComposerConfig",
        "library": "harmon.motion.generators.library:LibraryConfig",
        "file": "harmon.motion.generators.file:FileConfig",
        "mdm": "harmon.motion.generators.learned.config:MdmConfig",
        "momask": "harmon.motion.generators.learned.config:MomaskConfig",
    },
)


@dataclass(frozen=True)
class GenerationConfig:
    """What every generator is asked: which one, the seed and the motion's length."""

    generator: GeneratorName = option("composer", help="Human-motion generator.")
    seed: int = option(0, help="Random seed; the same seed gives the same motion.npz, byte for byte.")
    duration: float | None = option(
        None,
        help="Motion length in seconds (default: the generator's choice).",
        metavar="SECONDS",
        low=MIN_DURATION_S,
        high=MAX_DURATION_S,
        unit="seconds",
    )

    def __post_init__(self) -> None:
        check_fields(self)


def generator_config(name: str, options: Mapping[str, Any] | object | None = None) -> Any:
    """The config of generator ``name``: ``options`` as they are when already one, else built from them."""
    cls = CONFIGS.load(name)
    if isinstance(options, cls):
        return options
    if options is not None and not isinstance(options, Mapping):
        raise InputError(name, f"the {name} generator takes a {cls.__name__}, got {type(options).__name__}")
    given = {k: v for k, v in (options or {}).items() if v is not None}
    return config_from(cls, given, name)


def config_name(config: object) -> str:
    """The generator a config belongs to."""
    for name in CONFIGS:
        if type(config) is CONFIGS.load(name):
            return name
    raise InputError(type(config).__name__, f"not a generator config; generators: {', '.join(CONFIGS)}")


__all__ = ["CONFIGS", "GenerationConfig", "config_name", "generator_config"]
