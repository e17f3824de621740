"""``harmon retarget DIR_OR_GLOB --out OUT``: a dataset, with a progress bar and an ETA."""

from __future__ import annotations

import sys
from pathlib import Path

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from harmon.batch import BatchOptions, Record, run_batch


def is_batch(spec: Path) -> bool:
    """A folder or a glob pattern (a single existing file is not a batch)."""
    return spec.is_dir() or (not spec.exists() and any(c in str(spec) for c in "*?["))


def run_batch_command(spec: Path, out: Path, options: BatchOptions, jobs: int, ray: str | None) -> None:
    err = Console(stderr=True)
    with Progress(
        TextColumn("retarget"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        console=err,
        transient=True,
        disable=not sys.stderr.isatty(),
    ) as bars:
        task = bars.add_task("retarget", total=None)

        def progress(done: int, total: int, record: Record) -> None:
            bars.update(task, completed=done, total=total)
            if not sys.stderr.isatty():  # logs of a cluster job: one line per input
                eta = bars.tasks[0].time_remaining
                left = f", ETA {eta:.0f} s" if eta is not None else ""
                err.print(f"[{done}/{total}] {record.status} {record.output} ({record.seconds:.1f} s{left})")

        result = run_batch(spec, out, options, jobs=jobs, ray_address=ray, progress=progress)
    done = sum(r.status == "done" for r in result.records)
    rate = result.worker_frames_per_second
    console = Console()
    console.print(
        f"[bold]{out}[/bold]: {len(result.records)} inputs, {done} done ({result.skipped} unchanged, skipped),"
        f" {len(result.failed)} failed; {result.frames} frames in {result.seconds:.1f} s"
        + (f", {rate:.0f} frames/s per worker" if rate > 0 else "")
        + f"; index: {out / 'index.jsonl'}"
    )
    for record in result.failed:
        err.print(f"harmon: failed: {record.input}: {record.error}")
    if result.failed:
        raise typer.Exit(code=1)
