"""The composer backend: description -> motion plan -> joint trajectories, offline and deterministic."""

from __future__ import annotations

import logging
import math
from typing import Any

from harmon.configs import configured
from harmon.errors import InputError
from harmon.motion.generators.base import MAX_DURATION, GeneratedMotion
from harmon.motion.generators.composer.body import Body
from harmon.motion.generators.composer.config import ComposerConfig
from harmon.motion.generators.composer.interpret import interpret
from harmon.motion.generators.composer.limits import Caps
from harmon.motion.generators.composer.parser import parse
from harmon.motion.generators.composer.plan import MotionPlan
from harmon.motion.generators.composer.schedule import schedule
from harmon.motion.generators.composer.synthesis import synthesize
from harmon.types import HumanMotion

log = logging.getLogger(__name__)


def plan_motion(text: str, duration: float | None = None) -> MotionPlan:
    """The timed plan of a description (``duration`` [s] or its natural length, within the limits of
    ``limits.py``; each cap is said in the plan's notes)."""
    caps = Caps()
    return schedule(text, interpret(parse(caps.text(text))), duration, caps)


class ComposerGenerator:
    """Built-in motion composer: parses the description into a plan and synthesises it.

    Options: :class:`ComposerConfig` (``fps`` [Hz] of the output, ``height`` [m] of the body), or
    the same as keywords.
    """

    name = "composer"

    def __init__(self, config: ComposerConfig | None = None, /, **options: Any) -> None:
        self.config = configured(ComposerConfig, config, options, self.name)
        self.fps = float(self.config.fps)
        self.body = Body(height=float(self.config.height))

    def plan(self, text: str, duration: float | None = None) -> MotionPlan:
        return plan_motion(_check_text(text), _check_duration(duration))

    def generate(self, text: str, duration: float | None = None, seed: int = 0) -> GeneratedMotion:
        plan = self.plan(text, duration)
        if not isinstance(seed, int) or isinstance(seed, bool):
            raise InputError("seed", f"must be an integer, got {seed!r}")
        joints = synthesize(plan, self.fps, seed, self.body)
        if plan.idle:
            log.info("composer understood nothing in %r; idle motion", text[:80])
        human = HumanMotion(joints=joints, fps=self.fps, text=text, source="composer")
        return GeneratedMotion(
            human=human, plan=plan.to_dict(), unparsed=plan.unparsed, notes=plan.notes, cues=plan.cues()
        )


def _check_text(text: Any) -> str:
    if not isinstance(text, str):
        raise InputError("description", f"must be text, got {type(text).__name__}")
    return text


def _check_duration(duration: Any) -> float | None:
    if duration is None:
        return None
    try:
        value = float(duration)
    except (TypeError, ValueError):
        raise InputError("duration", f"must be a number of seconds, got {duration!r}") from None
    if not math.isfinite(value) or value <= 0 or value > MAX_DURATION:
        raise InputError("duration", f"must be between 0 and {MAX_DURATION:g} s, got {duration!r}")
    return value
