"""Progress of the commands: one rich bar per stage on a terminal, and a note for long work.

Whatever stderr is (a terminal, a pipe, a log file), a stage whose pace projects more than
``LONG_S`` seconds gets one note saying which stage, how far it is and how long it will take.
"""

from __future__ import annotations

import contextlib
import sys
import time
from collections.abc import Callable, Iterator

from harmon.cli import say

Progress = Callable[[str, int, int], None]  # (stage, done, total)

LONG_S = 60.0  # [s] work projected to take longer is announced
MEASURE_S = 3.0  # [s] of a stage before its pace is projected


class Pace:
    """Announces, once per stage, a stage projected to take longer than ``LONG_S``."""

    def __init__(self, clock: Callable[[], float] = time.monotonic) -> None:
        self.clock = clock
        self.started: dict[str, float] = {}
        self.announced: set[str] = set()

    def update(self, stage: str, done: int, total: int) -> None:
        now = self.clock()
        start = self.started.setdefault(stage, now)
        elapsed = now - start
        if stage in self.announced or done <= 0 or done >= total or elapsed < MEASURE_S:
            return
        projected = elapsed * total / done
        if projected > LONG_S:
            self.announced.add(stage)
            say("note", f"{stage}: {done} of {total} done after {elapsed:.0f} s; about {_minutes(projected)} in all")


def _minutes(seconds: float) -> str:
    return f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:.0f} min"


@contextlib.contextmanager
def stage_progress(enabled: bool = True) -> Iterator[Progress | None]:
    """Yield a ``(stage, done, total)`` callback: bars on a terminal, a note for long stages."""
    if not enabled:
        yield None
        return
    pace = Pace()
    if not sys.stderr.isatty():
        yield pace.update
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TaskID, TextColumn, TimeElapsedColumn

    with Progress(
        TextColumn("{task.description:>10}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=Console(stderr=True),
        transient=True,
    ) as bars:
        tasks: dict[str, TaskID] = {}

        def update(stage: str, done: int, total: int) -> None:
            if stage not in tasks:
                tasks[stage] = bars.add_task(stage, total=total)
            bars.update(tasks[stage], completed=done, total=total)
            pace.update(stage, done, total)

        yield update
