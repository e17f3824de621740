"""How ``harmon eval`` generates each prompt (the options of ``harmon generate``) and runs them."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any

from harmon.configs import check_fields, option
from harmon.edit.config import EditConfig

MAX_JOBS = 4 * (os.cpu_count() or 1)  # worker processes at most


@dataclass(frozen=True)
class EvalOptions:
    """The generation options of every prompt, whether to render, and how many prompts at once."""

    generator: str = "composer"
    robot: str = "gr1t1"  # the robot's reference (RobotModel.reference): what worker processes load
    seed: int = 0
    duration: float | None = None  # [s] None: the generator's choice
    render: bool = option(False, help="Render each motion (off by default: faster).", flag="--render/--no-render")
    generator_options: Any = field(default_factory=dict)  # the generator's config, or its options by name
    edit: EditConfig = field(default_factory=EditConfig)  # mode, llm, base_url, primitives
    jobs: int = option(1, help="Prompts generated in parallel processes.", low=1, high=MAX_JOBS)

    def __post_init__(self) -> None:
        check_fields(self)


__all__ = ["MAX_JOBS", "EvalOptions"]
