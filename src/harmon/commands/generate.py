"""``harmon generate``: a description to a robot motion."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Annotated

import typer

from harmon.commands.common import ForceOpt, only_with, output_dir, print_notes
from harmon.commands.generator_flags import LEARNED, generator_flags, generator_inputs
from harmon.commands.options import (
    BackendOpt,
    CheckpointsOpt,
    ClipOpt,
    DeviceOpt,
    DurationOpt,
    DynamicsOpt,
    Generator,
    GeneratorOpt,
    GuidanceOpt,
    Humanml3dOpt,
    LibraryOpt,
    LlmBaseUrlOpt,
    LlmOpt,
    ModelNameOpt,
    ModelOpt,
    ModeOpt,
    MotionFileOpt,
    PrimitivesOpt,
    ResNameOpt,
    RobotOpt,
    SeedOpt,
    StepsOpt,
    check_duration,
)
from harmon.commands.progress import stage_progress


def run(
    ctx: typer.Context,
    text: Annotated[
        str,
        typer.Argument(help='What the robot should do, e.g. "a person waves with the right hand".', metavar="TEXT"),
    ],
    out: Annotated[Path, typer.Option("--out", help="Output folder (replaced whole on success).")],
    generator: GeneratorOpt = Generator.composer,
    library: LibraryOpt = None,
    motion_file: MotionFileOpt = None,
    robot: RobotOpt = "gr1t1",
    seed: SeedOpt = 0,
    duration: DurationOpt = None,
    no_render: Annotated[
        bool, typer.Option("--no-render", help="Skip rendering the video and frames.", metavar="")
    ] = False,
    mode: ModeOpt = "harmon",
    llm: LlmOpt = "offline",
    llm_base_url: LlmBaseUrlOpt = None,
    primitives: PrimitivesOpt = "fixed",
    execute: Annotated[
        bool,
        typer.Option(
            "--execute",
            help="Run the execution stage last: DIR/execute/ (locomotion commands, upper-body targets, exports).",
            metavar="",
        ),
    ] = False,
    sim: Annotated[
        bool, typer.Option("--sim", help="With --execute: check the motion in MuJoCo physics.", metavar="")
    ] = False,
    rate: Annotated[float, typer.Option(help="With --execute: control rate in Hz.", metavar="HZ")] = 50.0,
    robot_backend: BackendOpt = "dry-run",
    model: ModelOpt = None,
    checkpoints: CheckpointsOpt = None,
    model_name: ModelNameOpt = None,
    res_name: ResNameOpt = None,
    clip: ClipOpt = None,
    steps: StepsOpt = None,
    guidance: GuidanceOpt = None,
    device: DeviceOpt = None,
    humanml3d: Humanml3dOpt = None,
    dynamics: DynamicsOpt = "on",
    force: ForceOpt = False,
) -> None:
    """Generate a robot motion from text: DIR/motion.npz, human_motion.npy, plan.json, report.json,
    config.json, video.mp4 and frames (unless --no-render), agents/ (the editing exchanges), execute/
    (with --execute). What was capped, not understood or replaced by a fallback is noted on stderr."""
    from harmon.agents.backend import backend_kind
    from harmon.commands.summary import print_summary
    from harmon.dynamics import DynamicsConfig
    from harmon.pipeline import EditOptions, ExecuteOptions, generate

    learned = generator in LEARNED
    only_with(ctx, execute, "with --execute", "sim", "rate", "robot_backend")
    only_with(ctx, mode != "none", "when editing (not with --mode none)", "llm", "primitives")
    only_with(ctx, mode not in ("none", "retarget-only"), "when the arms are adjusted", "primitives")
    only_with(ctx, backend_kind(llm)[0] == "openai", "with a model (--llm MODEL)", "llm_base_url")
    check_duration(duration)
    options = generator_flags(ctx, generator)
    edit = EditOptions(mode=mode, llm=llm, base_url=llm_base_url, primitives=primitives)
    executing = ExecuteOptions(rate=rate, sim=sim, backend=robot_backend) if execute else None
    out = output_dir(out, force, inputs=generator_inputs(ctx))
    with stage_progress() as progress:
        if progress is not None and learned:  # their sampling steps get a bar
            options["progress"] = functools.partial(progress, "generate")
        result = generate(
            text,
            out,
            generator=generator.value,
            robot=robot,
            seed=seed,
            duration=duration,
            render=not no_render,
            generator_options=options,
            progress=progress,
            edit=edit,
            execute=executing,
            force=force,
            notify=lambda note: print_notes([note]),
            dynamics=DynamicsConfig(dynamics=dynamics),
        )
    print_summary(result)
