"""``harmon eval``: measure text alignment on a prompts file with checkable predicates."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Callable, Iterator
from dataclasses import replace
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.markup import escape
from rich.table import Table

from harmon.commands.common import ForceOpt, console, output_dir
from harmon.commands.flags import Configs, Part, takes
from harmon.commands.parts import EDIT, GENERATION, GENERATOR_CONFIGS, ROBOT, RobotChoice
from harmon.commands.progress import Pace
from harmon.edit.config import EditConfig
from harmon.evaluate.config import EvalOptions
from harmon.motion.generators.config import GenerationConfig


@takes(*GENERATION, ROBOT, EDIT, Part(EvalOptions, "Evaluation"))
def run(
    prompts: Annotated[Path, typer.Argument(help="JSON-lines prompts file: {id, text, preds} per line.")],
    out: Annotated[Path, typer.Option("--out", help="Output folder: one folder per prompt id and results.json.")],
    force: ForceOpt = False,
    *,
    configs: Configs,
) -> None:
    """Generate every prompt, check its predicates and the output contract; print a table, write DIR/results.json."""
    from harmon.evaluate.runner import run_eval
    from harmon.robots import load_robot

    generation = configs.get(GenerationConfig)
    robot = load_robot(configs.get(RobotChoice).robot)  # the one robot every prompt's stages receive
    options = replace(
        configs.get(EvalOptions),
        generator=generation.generator,
        robot=robot.reference,
        seed=generation.seed,
        duration=generation.duration,
        generator_options=configs.first(GENERATOR_CONFIGS),
        edit=configs.get(EditConfig),
    )
    out = output_dir(out, force, inputs=[prompts, *configs.inputs()])
    with _bars() as advance:
        evaluated = run_eval(prompts, out, options, robot=robot, on_result=advance, force=force)
    _print(evaluated, prompts, out)


@contextlib.contextmanager
def _bars() -> Iterator[Callable[[Any, int, int], None]]:
    """``advance(result, done, total)``: a bar on a terminal, and a note for a long run."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    columns = (
        TextColumn("eval"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("{task.description}"),
    )
    with Progress(*columns, console=Console(stderr=True), transient=True, disable=not sys.stderr.isatty()) as bars:
        task, pace = bars.add_task("", total=None), Pace()

        def advance(result: Any, done: int, total: int) -> None:
            verdict = "pass" if result.passed else "FAIL"
            bars.update(task, completed=done, total=total, description=f"{result.id} {verdict}")
            pace.update("eval", done, total)

        yield advance


def _print(evaluated: Any, prompts: Path, out: Path) -> None:
    table = Table(title=f"harmon eval {prompts.name}", show_lines=False)
    for col in ("id", "text", "result", "failing (measured)", "s"):
        table.add_column(col, overflow="fold")
    for r in evaluated.results:
        verdict = "[green]pass[/green]" if r.passed else "[red]FAIL[/red]"
        table.add_row(escape(r.id), escape(r.text), verdict, escape(r.failure()), f"{r.seconds:.1f}")
    shown = console()
    shown.print(table)
    s = evaluated.summary()
    shown.print(
        f"[bold]{s['passed']}/{s['total']} passed[/bold] (predicates {s['predicates_passed']}, contract "
        f"{s['contract_passed']}, errors {s['errors']}) in {s['seconds']:.1f} s; results: {escape(str(out / 'results.json'))}"
    )
