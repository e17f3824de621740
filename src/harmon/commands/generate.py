"""``harmon generate``: a description to a robot motion."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import typer

from harmon.commands.common import ForceOpt, output_dir, print_notes
from harmon.commands.flags import Configs, Part, takes
from harmon.commands.parts import EDIT, GENERATION, GENERATOR_CONFIGS, ROBOT, RobotChoice
from harmon.commands.progress import stage_progress
from harmon.configs import When, option
from harmon.dynamics.config import DynamicsConfig
from harmon.edit.config import EditConfig
from harmon.execute.config import ExecuteConfig
from harmon.motion.generators.config import GenerationConfig


@dataclass(frozen=True)
class Stages:
    """The stages after editing that ``harmon generate`` runs."""

    no_render: bool = option(False, help="Skip rendering the video and frames.")
    execute: bool = option(
        False, help="Run the execution stage last: DIR/execute/ (locomotion commands, upper-body targets, exports)."
    )


STAGES = Part(Stages, "Stages")
EXECUTE = Part(
    ExecuteConfig,
    "Execution",
    when=When("execute", (True,), text="with --execute"),
    only=("rate", "sim", "sim_base", "backend"),
)


@takes(*GENERATION, ROBOT, EDIT, Part(DynamicsConfig, "Dynamics"), STAGES, EXECUTE)
def run(
    text: Annotated[
        str,
        typer.Argument(help='What the robot should do, e.g. "a person waves with the right hand".', metavar="TEXT"),
    ],
    out: Annotated[Path, typer.Option("--out", help="Output folder (replaced whole on success).")],
    force: ForceOpt = False,
    *,
    configs: Configs,
) -> None:
    """Generate a robot motion from text: DIR/motion.npz, human_motion.npy, plan.json, report.json,
    config.json, video.mp4 and frames (unless --no-render), agents/ (the editing exchanges), execute/
    (with --execute). What was capped, not understood or replaced by a fallback is noted on stderr."""
    from harmon.commands.summary import print_summary
    from harmon.pipeline import generate
    from harmon.robots import load_robot

    generation = configs.get(GenerationConfig)
    robot = load_robot(configs.get(RobotChoice).robot)  # the one robot every stage receives
    out = output_dir(out, force, inputs=configs.inputs())
    with stage_progress() as progress:
        result = generate(
            text,
            out,
            generator=generation.generator,
            robot=robot,
            seed=generation.seed,
            duration=generation.duration,
            render=not configs.get(Stages).no_render,
            generator_options=configs.first(GENERATOR_CONFIGS),
            progress=progress,
            edit=configs.get(EditConfig),
            dynamics=configs.get(DynamicsConfig),
            execute=configs.optional(ExecuteConfig),
            force=force,
            notify=lambda note: print_notes([note]),
        )
    print_summary(result)
