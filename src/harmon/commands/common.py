"""Conventions every command follows, in one place: ``--out`` / ``--force``, options that do not
apply, notes on stderr, and long work that says why it is long.

A new command takes ``ctx: typer.Context`` and ``force: ForceOpt``, calls :func:`output_dir`
before any work, :func:`only_with` for each option that needs another, prints its summary on
stdout and :func:`print_notes` on stderr. Errors are raised as ``HarmonError``; ``harmon.cli``
turns them into one line and exit code 2.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Annotated

import typer
from typer._click.core import ParameterSource

from harmon.cli import say
from harmon.errors import InputError
from harmon.io.outdir import check_out_dir

ForceOpt = Annotated[
    bool,
    typer.Option(
        "--force",
        help="Replace --out even when it is a plain file or a non-empty folder that is not a Harmon output.",
        metavar="",
    ),
]


def flag(ctx: typer.Context, name: str) -> str:
    """The command-line spelling of parameter ``name`` (e.g. ``--motion-file``)."""
    for param in ctx.command.params:
        if param.name == name:
            longs = [o for o in param.opts if o.startswith("--")]
            return longs[0] if longs else name
    return f"--{name.replace('_', '-')}"


def given(ctx: typer.Context, name: str) -> bool:
    """Whether the user set option ``name`` on the command line (not its default)."""
    return ctx.get_parameter_source(name) is ParameterSource.COMMANDLINE


def only_with(ctx: typer.Context, applies: bool, when: str, *names: str) -> None:
    """Refuse options ``names`` that were given although they do not apply (``applies`` False)."""
    if applies:
        return
    for name in names:
        if given(ctx, name):
            raise InputError(flag(ctx, name), f"applies only {when}")


def output_dir(out: Path, force: bool, *, inputs: Iterable[Path | None] = (), in_place: bool = False) -> Path:
    """``out`` once it is safe to write (see :func:`harmon.io.outdir.check_out_dir`)."""
    return check_out_dir(out, force=force, inputs=[p for p in inputs if p is not None], in_place=in_place)


def print_notes(notes: Iterable[str]) -> None:
    """Each note as one line ``harmon: note: ...`` on stderr."""
    for note in notes:
        say("note", note)
