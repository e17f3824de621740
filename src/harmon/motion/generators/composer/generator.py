"""The composer backend: description -> motion plan -> joint trajectories, offline and deterministic."""

from __future__ import annotations

import copy
import logging
import math
from dataclasses import replace
from typing import TYPE_CHECKING, Any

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

if TYPE_CHECKING:
    from harmon.agents.ask import Recorder
    from harmon.agents.backend import ModelBackend
    from harmon.robots.model import RobotModel

log = logging.getLogger(__name__)


def plan_motion(text: str, duration: float | None = None, metre: float = 1.0) -> MotionPlan:
    """The timed plan of a description (``duration`` [s] or its natural length, within the limits of
    ``limits.py``; each cap is said in the plan's notes). ``metre``: the body's metres that make one
    metre on the robot the motion is for (a distance said in metres is drawn that much longer)."""
    caps = Caps()
    plan = schedule(text, interpret(parse(caps.text(text)), metre), duration, caps)
    return replace(plan, metre=float(metre))


def planned_motion(
    text: str, duration: float | None, metre: float, model: ModelBackend, recorder: Recorder | None = None
) -> MotionPlan:
    """The timed plan of a description as a language model read it, in the composer's vocabulary
    (``vocabulary.py``, validated by ``planned.py``); when its answer cannot be used, the composer's
    own reading, with a note saying so."""
    from harmon.agents.errors import AgentAnswerError, LlmRequestError
    from harmon.agents.roles import plan as ask_plan
    from harmon.motion.generators.composer.planned import ModelPlan, interpreted
    from harmon.motion.generators.composer.vocabulary import plan_schema, vocabulary_table

    caps = Caps()
    read = caps.text(text)
    try:
        answer = ask_plan(model, read, ModelPlan, vocabulary_table(), plan_schema(), recorder)
    except (AgentAnswerError, LlmRequestError) as exc:
        caps.note(f"the model's plan could not be used ({exc}); the composer read the description itself")
        return replace(schedule(text, interpret(parse(read), metre), duration, caps), metre=float(metre))
    clauses, notes = interpreted(answer, metre)
    for note in notes:
        caps.note(note)
    plan = schedule(text, clauses, duration, caps)
    return replace(plan, metre=float(metre), extra={"planned_by": model.label})


class ComposerGenerator:
    """Built-in motion composer: parses the description into a plan and synthesises it.

    Options: :class:`ComposerConfig` (``fps`` [Hz] of the output, ``height`` [m] of the body), or
    the same as keywords. Made for a robot (:meth:`for_robot`), a distance said in metres is that many
    metres on the robot; with a language model (:meth:`with_model`), the model reads the description
    into the plan.
    """

    name = "composer"

    def __init__(self, config: ComposerConfig | None = None, /, **options: Any) -> None:
        self.config = configured(ComposerConfig, config, options, self.name)
        self.fps = float(self.config.fps)
        self.body = Body(height=float(self.config.height))
        self.metre = 1.0  # the body's metres per metre on the robot the motions are for
        self.model: ModelBackend | None = None  # a language model that reads the descriptions, if any
        self.recorder: Recorder | None = None  # where its exchanges are recorded

    def for_robot(self, robot: RobotModel) -> ComposerGenerator:
        """This composer making motions for ``robot``: retargeting scales the body's path by the robot's
        leg length over the body's, so a distance said in metres is drawn longer by the inverse."""
        from harmon.retarget.shape_fit import robot_leg_length

        fitted = copy.copy(self)
        fitted.metre = self.body.leg / robot_leg_length(robot)
        return fitted

    def with_model(self, model: ModelBackend, recorder: Recorder | None = None) -> ComposerGenerator:
        """This composer with a language model reading each description into a plan in its vocabulary."""
        reading = copy.copy(self)
        reading.model, reading.recorder = model, recorder
        return reading

    def plan(self, text: str, duration: float | None = None) -> MotionPlan:
        text, duration = _check_text(text), _check_duration(duration)
        if self.model is not None:
            return planned_motion(text, duration, self.metre, self.model, self.recorder)
        return plan_motion(text, duration, self.metre)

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
