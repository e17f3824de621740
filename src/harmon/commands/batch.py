"""``harmon retarget DIR_OR_GLOB --out OUT``: a dataset, with a progress bar and an ETA."""

from __future__ import annotations

import sys
from pathlib import Path

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from harmon.batch import BatchConfig, BatchOptions, BatchResult, Record, run_batch
from harmon.commands.common import console
from harmon.motion.importers.config import ImportConfig

MOST_FAILED = 5  # checks named in the summary


def run_batch_command(spec: Path, out: Path, robot: str, source: ImportConfig, batch: BatchConfig) -> None:
    """Retarget every input of ``spec`` into ``out``; exit code 1 when an input failed."""
    err = console(stderr=True)
    options = BatchOptions(
        robot=robot,  # RobotModel.reference: a built-in name or the spec's absolute path (workers may run elsewhere)
        source=source.absolute(),
    )
    columns = (TextColumn("retarget"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TextColumn("ETA"))
    with Progress(
        *columns, TimeRemainingColumn(), console=err, transient=True, disable=not sys.stderr.isatty()
    ) as bars:
        task = bars.add_task("retarget", total=None)

        def progress(done: int, total: int, record: Record) -> None:
            bars.update(task, completed=done, total=total)
            if not sys.stderr.isatty():  # logs of a cluster job: one line per input
                eta = bars.tasks[0].time_remaining
                left = f", ETA {eta:.0f} s" if eta is not None else ""
                err.print(
                    f"[{done}/{total}] {record.status} {record.output} ({record.seconds:.1f} s{left})", markup=False
                )

        result = run_batch(spec, out, options, jobs=batch.jobs, ray_address=batch.ray, progress=progress)
    console().print(summary(result), markup=False)
    for record in result.failed:
        err.print(f"harmon: failed: {record.input}: {record.error}", markup=False)
    if result.failed:
        raise typer.Exit(code=1)


def summary(result: BatchResult) -> str:
    """One line: inputs, done and failed, how many pass every quality check and which checks fail most,
    and what this run itself retargeted."""
    done = sum(r.status == "done" for r in result.records)
    line = f"{result.out}: {len(result.records)} inputs, {done} done ({result.skipped} unchanged, skipped)"
    line += f", {len(result.failed)} failed; {result.passing} of {done} pass every quality check"
    failing = result.failing_checks()
    if failing:
        shown = ", ".join(f"{name} {count}" for name, count in failing[:MOST_FAILED])
        line += f" (failing most: {shown})"
    if result.ran:
        rate = result.worker_frames_per_second
        line += f"; this run: {len(result.ran)} retargeted, {result.frames_run} frames in {result.seconds:.1f} s"
        line += f", {rate:.0f} frames/s per worker" if rate > 0 else ""
    else:
        line += "; this run: nothing to retarget"
    return line + f"; index: {result.out / 'index.jsonl'}"


__all__ = ["run_batch_command", "summary"]
