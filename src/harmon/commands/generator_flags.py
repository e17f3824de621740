"""The flags that choose and configure a motion generator, shared by ``harmon generate`` and ``harmon eval``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from harmon.commands.common import only_with
from harmon.commands.options import Generator, generator_options, learned_options

LEARNED = (Generator.mdm, Generator.momask)
LEARNED_FLAGS = ("model", "checkpoints", "model_name", "res_name", "clip", "steps", "guidance", "device", "humanml3d")
INPUT_FLAGS = ("library", "motion_file", "model", "checkpoints", "clip", "humanml3d")  # files a run reads


def generator_flags(ctx: typer.Context, generator: Generator) -> dict[str, Any]:
    """The options of ``generator`` from the command's generator flags; a flag of another generator is refused.

    The flags are the command's parameters ``library``, ``motion_file`` and :data:`LEARNED_FLAGS`; a
    missing required one (``--library``, ``--model``, ...) is an input error.
    """
    only_with(ctx, generator is Generator.library, "with --generator library", "library")
    only_with(ctx, generator is Generator.file, "with --generator file", "motion_file")
    only_with(ctx, generator is Generator.mdm, "with --generator mdm", "model", "humanml3d")
    only_with(ctx, generator is Generator.momask, "with --generator momask", "checkpoints", "model_name", "res_name")
    only_with(ctx, generator in LEARNED, "with --generator mdm or momask", "clip", "steps", "guidance", "device")
    options = generator_options(generator.value, ctx.params.get("library"), ctx.params.get("motion_file"))
    options.update(learned_options(generator.value, **{name: ctx.params.get(name) for name in LEARNED_FLAGS}))
    return options


def generator_inputs(ctx: typer.Context) -> list[Path]:
    """The files and folders the generator flags name (``--out`` must never replace one of them)."""
    return [ctx.params[name] for name in INPUT_FLAGS if ctx.params.get(name) is not None]
