"""The configs several commands take, as :class:`~harmon.commands.flags.Part` values: the robot,
the generator and its options, the editing stage."""

from __future__ import annotations

from dataclasses import dataclass

from harmon.commands.flags import Part
from harmon.configs import When, option
from harmon.edit.config import EditConfig
from harmon.motion.generators.config import CONFIGS, GenerationConfig


@dataclass(frozen=True)
class RobotChoice:
    """The robot a command makes a motion for."""

    robot: str = option(
        "gr1t1",
        help="Robot: a built-in name (harmon robots) or the path of a robot spec (spec.toml).",
        metavar="NAME|SPEC",
    )


@dataclass(frozen=True)
class RecalledRobot:
    """For a command reading a motion folder: the motion records its robot, unless told."""

    robot: str | None = option(
        None,
        help="Your robot's spec.toml, for a motion of your own robot (default: the spec the motion records).",
        metavar="SPEC",
    )


ROBOT = Part(RobotChoice, "Robot")
RECALLED_ROBOT = Part(RecalledRobot, "Robot")
TITLES = {"composer": "Composer", "library": "Library", "file": "File", "mdm": "MDM", "momask": "MoMask"}
# --generator NAME and the options of each generator, which apply only with it
GENERATION = (
    Part(GenerationConfig, "Motion"),
    *(Part(CONFIGS.load(n), TITLES.get(n, n), when=When("generator", (n,))) for n in CONFIGS),
)
GENERATOR_CONFIGS = tuple(CONFIGS.load(n) for n in CONFIGS)
EDIT = Part(EditConfig, "Editing")

__all__ = ["EDIT", "GENERATION", "GENERATOR_CONFIGS", "RECALLED_ROBOT", "ROBOT", "RecalledRobot", "RobotChoice"]
