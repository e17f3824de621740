"""``harmon eval``: measure text alignment on a prompts file with checkable predicates."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from harmon.commands.common import ForceOpt, only_with, output_dir
from harmon.commands.generator_flags import generator_flags, generator_inputs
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
)
from harmon.commands.progress import Pace
from harmon.errors import InputError

MAX_JOBS = 4 * (os.cpu_count() or 1)


def run(
    ctx: typer.Context,
    prompts: Annotated[Path, typer.Argument(help="JSON-lines prompts file: {id, text, preds} per line.")],
    out: Annotated[Path, typer.Option("--out", help="Output folder: one folder per prompt id and results.json.")],
    generator: GeneratorOpt = Generator.composer,
    library: LibraryOpt = None,
    motion_file: MotionFileOpt = None,
    robot: RobotOpt = "gr1t1",
    seed: SeedOpt = 0,
    duration: DurationOpt = None,
    render: Annotated[
        bool, typer.Option("--render/--no-render", help="Render each motion (off by default: faster).")
    ] = False,
    mode: ModeOpt = "harmon",
    llm: LlmOpt = "offline",
    llm_base_url: LlmBaseUrlOpt = None,
    primitives: PrimitivesOpt = "fixed",
    jobs: Annotated[int, typer.Option(help=f"Prompts generated in parallel processes, 1 to {MAX_JOBS}.")] = 1,
    model: ModelOpt = None,
    checkpoints: CheckpointsOpt = None,
    model_name: ModelNameOpt = None,
    res_name: ResNameOpt = None,
    clip: ClipOpt = None,
    steps: StepsOpt = None,
    guidance: GuidanceOpt = None,
    device: DeviceOpt = None,
    humanml3d: Humanml3dOpt = None,
    force: ForceOpt = False,
) -> None:
    """Generate every prompt, check its predicates and the output contract; print a table, write DIR/results.json."""
    from harmon.agents.backend import backend_kind
    from harmon.evaluate.runner import EvalOptions, run_eval
    from harmon.pipeline import EditOptions

    only_with(ctx, mode != "none", "when editing (not with --mode none)", "llm", "primitives")
    only_with(ctx, backend_kind(llm)[0] == "openai", "with a model (--llm MODEL)", "llm_base_url")
    check_duration(duration)
    if not 1 <= jobs <= MAX_JOBS:
        raise InputError("--jobs", f"must be between 1 and {MAX_JOBS}, got {jobs}")
    generating = generator_flags(ctx, generator)
    out = output_dir(out, force, inputs=[prompts, *generator_inputs(ctx)])
    options = EvalOptions(
        generator=generator.value,
        robot=robot,
        seed=seed,
        duration=duration,
        render=render,
        generator_options=generating,
        edit=EditOptions(mode=mode, llm=llm, base_url=llm_base_url, primitives=primitives),
        jobs=jobs,
    )
    console = Console()
    with Progress(
        TextColumn("eval"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("{task.description}"),
        console=Console(stderr=True),
        transient=True,
        disable=not sys.stderr.isatty(),
    ) as bars:
        task = bars.add_task("", total=None)
        pace = Pace()

        def advance(result, done: int, total: int) -> None:
            bars.update(
                task, completed=done, total=total, description=f"{result.id} {'pass' if result.passed else 'FAIL'}"
            )
            pace.update("eval", done, total)

        run_ = run_eval(prompts, out, options, on_result=advance, force=force)
    table = Table(title=f"harmon eval {prompts.name}", show_lines=False)
    for col in ("id", "text", "result", "failing (measured)", "s"):
        table.add_column(col, overflow="fold")
    for r in run_.results:
        verdict = "[green]pass[/green]" if r.passed else "[red]FAIL[/red]"
        skipped = "; ".join(dict.fromkeys(p.missing for p in r.not_applicable))
        shown = r.failure() + (f" (not applicable: {skipped})" if skipped else "")
        table.add_row(escape(r.id), escape(r.text), verdict, escape(shown.strip()), f"{r.seconds:.1f}")
    console.print(table)
    s = run_.summary()
    console.print(
        f"[bold]{s['passed']}/{s['total']} passed[/bold] (predicates {s['predicates_passed']}, contract "
        f"{s['contract_passed']}, errors {s['errors']}"
        + (
            f"; {s['predicates_not_applicable']} predicates not applicable on this robot"
            if s["predicates_not_applicable"]
            else ""
        )
        + f") in {s['seconds']:.1f} s; results: {escape(str(out / 'results.json'))}"
    )
