"""Conventions every command follows, in one place: ``--out`` / ``--force``, the console, notes on stderr.

A new command takes its arguments, ``--out`` and ``force: ForceOpt`` as parameters and everything
else from configs (:mod:`harmon.commands.flags`), calls :func:`output_dir` before any work, prints
its summary on stdout through :func:`console` and :func:`print_notes` on stderr. Errors are raised
as ``HarmonError``; ``harmon.cli`` turns them into one line and exit code 2.
"""

from __future__ import annotations

import os
import socket
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from harmon.cli import say
from harmon.io.outdir import check_out_dir

if TYPE_CHECKING:
    from rich.console import Console

ForceOpt = Annotated[
    bool,
    typer.Option(
        "--force",
        help="Replace --out even when it is a plain file or a non-empty folder that is not a Harmon output.",
        metavar="",
    ),
]
EVERY_ADDRESS = ("0.0.0.0", "::", "")  # a server bound to one of these listens on every interface
UNWRAPPED = 100_000  # [characters] line width when stdout is a file or a pipe: a line is never cut


def console(stderr: bool = False) -> Console:
    """The console a command prints to: a terminal's width, or no wrapping at all when the output is
    a file, a pipe or a CI log (unless ``COLUMNS`` says otherwise)."""
    from rich.console import Console

    stream = sys.stderr if stderr else sys.stdout
    if stream.isatty() or os.environ.get("COLUMNS"):
        return Console(stderr=stderr)
    return Console(stderr=stderr, width=UNWRAPPED, soft_wrap=True)


def output_dir(out: Path, force: bool, *, inputs: Iterable[Path | None] = (), in_place: bool = False) -> Path:
    """``out`` once it is safe to write (see :func:`harmon.io.outdir.check_out_dir`)."""
    return check_out_dir(out, force=force, inputs=[p for p in inputs if p is not None], in_place=in_place)


def print_notes(notes: Iterable[str]) -> None:
    """Each note as one line ``harmon: note: ...`` on stderr."""
    for note in notes:
        say("note", note)


def served_at(host: str, port: int) -> str:
    """Where a server bound to ``host`` is reached: its own address, or, bound to every address,
    this machine's name (and the local URL)."""
    if host not in EVERY_ADDRESS:
        shown = f"[{host}]" if ":" in host else host
        return f"http://{shown}:{port}/"
    return f"http://{socket.gethostname()}:{port}/ (every address of this machine; here: http://127.0.0.1:{port}/)"
