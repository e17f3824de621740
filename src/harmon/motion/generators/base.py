"""The human-motion generator interface: text, duration, seed -> HumanMotion + what was understood."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from harmon.cues import MotionCues
from harmon.limits import MAX_DURATION_S
from harmon.types import HumanMotion

if TYPE_CHECKING:
    from harmon.agents.ask import Recorder
    from harmon.agents.backend import ModelBackend
    from harmon.robots.model import RobotModel

# [s] the longest motion a generator makes, from a description or a requested duration (one limit for all)
MAX_DURATION = MAX_DURATION_S


@dataclass(frozen=True)
class GeneratedMotion:
    """A generator's output: the motion and a JSON-serialisable record of what it understood."""

    human: HumanMotion
    plan: dict[str, Any] = field(default_factory=dict)  # written to plan.json
    unparsed: tuple[str, ...] = ()  # phrases of the text the generator did not use
    notes: tuple[str, ...] = ()  # one line each: what was capped or which fallback was taken
    cues: MotionCues | None = None  # the head and hand cues it read, for the editing stage (None: none read)


class MotionGenerator(Protocol):
    """Anything that turns a description into a human motion."""

    name: str

    def generate(self, text: str, duration: float | None = None, seed: int = 0) -> GeneratedMotion:
        """``duration`` [s] or None for the generator's own choice; same seed, same motion."""
        ...


@runtime_checkable
class FitsRobot(Protocol):
    """A generator that can make its motions for one robot (the composer: a distance said in metres
    is that many metres on the robot once the motion is fitted to it)."""

    def for_robot(self, robot: RobotModel) -> MotionGenerator:
        """This generator, making motions for ``robot``."""
        ...


def fitted_to(generator: MotionGenerator, robot: RobotModel) -> MotionGenerator:
    """``generator`` making its motions for ``robot`` when it can, else ``generator`` itself."""
    return generator.for_robot(robot) if isinstance(generator, FitsRobot) else generator


@runtime_checkable
class ReadsWithModel(Protocol):
    """A generator whose reading of a description a language model can do (the composer's plan)."""

    def with_model(self, model: ModelBackend, recorder: Recorder | None = None) -> MotionGenerator:
        """This generator, with ``model`` reading each description (exchanges to ``recorder``)."""
        ...


def read_with(generator: MotionGenerator, model: ModelBackend, recorder: Recorder | None = None) -> MotionGenerator:
    """``generator`` with ``model`` reading its descriptions when it can, else ``generator`` itself."""
    return generator.with_model(model, recorder) if isinstance(generator, ReadsWithModel) else generator
