"""``harmon generate``: a description to a robot motion."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Annotated

import typer

from harmon.commands.options import (
    CheckpointsOpt,
    ClipOpt,
    DeviceOpt,
    DurationOpt,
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
    generator_options,
    learned_options,
)
from harmon.commands.progress import stage_progress
from harmon.commands.summary import print_summary


def run(
    text: Annotated[str, typer.Argument(help='What the robot should do, e.g. "a person waves with the right hand".')],
    out: Annotated[Path, typer.Option("--out", help="Output folder (replaced whole on success).")],
    generator: GeneratorOpt = Generator.composer,
    library: LibraryOpt = None,
    motion_file: MotionFileOpt = None,
    robot: RobotOpt = "gr1t1",
    seed: SeedOpt = 0,
    duration: DurationOpt = None,
    no_render: Annotated[bool, typer.Option("--no-render", help="Skip rendering the video and frames.")] = False,
    mode: ModeOpt = "harmon",
    llm: LlmOpt = "offline",
    llm_base_url: LlmBaseUrlOpt = None,
    primitives: PrimitivesOpt = "fixed",
    execute: Annotated[
        bool,
        typer.Option(
            "--execute",
            help="Run the execution stage last: DIR/execute/ (locomotion commands, upper-body targets, exports).",
        ),
    ] = False,
    sim: Annotated[bool, typer.Option("--sim", help="With --execute: check the motion in MuJoCo physics.")] = False,
    rate: Annotated[float, typer.Option(help="With --execute: control rate in Hz.")] = 50.0,
    robot_backend: Annotated[str, typer.Option(help="With --execute: robot backend (dry-run).")] = "dry-run",
    model: ModelOpt = None,
    checkpoints: CheckpointsOpt = None,
    model_name: ModelNameOpt = None,
    res_name: ResNameOpt = None,
    clip: ClipOpt = None,
    steps: StepsOpt = None,
    guidance: GuidanceOpt = None,
    device: DeviceOpt = None,
    humanml3d: Humanml3dOpt = None,
) -> None:
    """Generate a robot motion from text: DIR/motion.npz, human_motion.npy, plan.json, report.json,
    video.mp4 and frames (unless --no-render), agents/ (the editing exchanges), execute/ (with --execute)."""
    from harmon.pipeline import EditOptions, ExecuteOptions, generate

    check_duration(duration)
    options = generator_options(generator.value, library, motion_file)
    options.update(
        learned_options(
            generator.value,
            model=model,
            checkpoints=checkpoints,
            model_name=model_name,
            res_name=res_name,
            clip=clip,
            steps=steps,
            guidance=guidance,
            device=device,
            humanml3d=humanml3d,
        )
    )
    with stage_progress() as progress:
        if progress is not None and generator.value in ("mdm", "momask"):  # their sampling steps get a bar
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
            edit=EditOptions(mode=mode, llm=llm, base_url=llm_base_url, primitives=primitives),
            execute=ExecuteOptions(rate=rate, sim=sim, backend=robot_backend) if execute else None,
        )
    print_summary(result)
