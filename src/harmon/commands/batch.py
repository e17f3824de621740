"""Datasets on the command line: ``harmon retarget DIR_OR_GLOB --out OUT`` and the progress bar with an
ETA that it and a dataset ``harmon export`` show."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from harmon.batch import BatchConfig, BatchOptions, BatchResult, Record, run_batch
from harmon.commands.common import console
from harmon.motion.importers.config import ImportConfig

MOST_FAILED = 5  # checks named in the summary


@contextlib.contextmanager
def batch_progress(label: str) -> Iterator[Callable[[int, int, str, float], None]]:
    """A progress bar with an ETA on stderr; yields ``update(done, total, what, seconds)``. Without a
    terminal (the logs of a cluster job) each update is one line instead."""
    err = console(stderr=True)
    columns = (TextColumn(label), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TextColumn("ETA"))
    with Progress(
        *columns, TimeRemainingColumn(), console=err, transient=True, disable=not sys.stderr.isatty()
    ) as bars:
        task = bars.add_task(label, total=None)

        def update(done: int, total: int, what: str, seconds: float) -> None:
            bars.update(task, completed=done, total=total)
            if not sys.stderr.isatty():
                eta = bars.tasks[0].time_remaining
                left = f", ETA {eta:.0f} s" if eta is not None else ""
                err.print(f"[{done}/{total}] {what} ({seconds:.1f} s{left})", markup=False)

        yield update


def run_batch_command(spec: Path, out: Path, robot: str, source: ImportConfig, batch: BatchConfig) -> None:
    """Retarget every input of ``spec`` into ``out``; exit code 1 when an input failed."""
    err = console(stderr=True)
    options = BatchOptions(
        robot=robot,  # RobotModel.reference: a built-in name or the spec's absolute path (workers may run elsewhere)
        source=source.absolute(),
    )
    with batch_progress("retarget") as update:

        def progress(done: int, total: int, record: Record) -> None:
            update(done, total, f"{record.status} {record.output}", record.seconds)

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


__all__ = ["batch_progress", "run_batch_command", "summary"]
