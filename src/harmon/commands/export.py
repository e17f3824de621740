"""``harmon export``: a motion, or a whole retargeted dataset, in the format a tracking trainer reads."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from harmon.batch.index import batch_folder
from harmon.batch.tasks import BatchConfig
from harmon.commands.common import ForceOpt, console, output_dir, print_notes
from harmon.commands.flags import Configs, Part, takes
from harmon.commands.parts import RECALLED_ROBOT, RecalledRobot
from harmon.configs import When
from harmon.export.config import ExportConfig

if TYPE_CHECKING:  # --help loads no kinematics library
    from harmon.export.api import ExportResult
    from harmon.export.inputs import ExportInputs
    from harmon.robots.model import RobotModel

SHOWN_CLIPS = 10  # clips listed in the summary (manifest.json lists them all)


def is_batch_output(path: Path) -> bool:
    """A batch output of ``harmon retarget``: a folder holding ``index.jsonl``, or that file."""
    return batch_folder(path) is not None


DATASET = Part(
    BatchConfig, "Batch", when=When("input", test=is_batch_output, text="to a batch output (a folder with index.jsonl)")
)


@takes(Part(ExportConfig, "Export"), DATASET, RECALLED_ROBOT)
def run(
    input: Annotated[
        Path,
        typer.Argument(
            help="A motion folder (holding motion.npz), a motion.npz, or a batch output of harmon retarget "
            "(its index.jsonl: every motion it finished)."
        ),
    ],
    out: Annotated[Path, typer.Option("--out", help="Output folder (replaced whole on success).")],
    force: ForceOpt = False,
    *,
    configs: Configs,
) -> None:
    """Export motions for a tracking trainer (mjlab, BeyondMimic, holosoma, ProtoMotions, SONIC, GMR, CSV): one
    file or folder per motion, manifest.json and config.json in OUT; docs/export.md has every convention."""
    from harmon.export.inputs import export_inputs
    from harmon.robots.saved import open_motion

    config = configs.get(ExportConfig)
    inputs = export_inputs(input, config.source)
    # the one robot every clip is written for: --robot, else the one the first motion records
    robot = open_motion(inputs.clips[0].motion, configs.get(RecalledRobot).robot).robot
    out = output_dir(out, force, inputs=[input, *configs.inputs()])
    result = _export(inputs, robot, config, configs.optional(BatchConfig), out, force)
    _print(result)
    if result.failed:
        raise typer.Exit(code=1)


def _export(
    inputs: ExportInputs, robot: RobotModel, config: ExportConfig, batch: BatchConfig | None, out: Path, force: bool
) -> ExportResult:
    from harmon.commands.batch import batch_progress
    from harmon.export.api import export_motions

    if batch is None:
        return export_motions(inputs, robot, config, out, force=force)
    with batch_progress("export") as update:

        def progress(done: int, total: int, outcome: Any) -> None:
            update(done, total, f"{'done' if outcome.done else 'failed'} {outcome.name}", outcome.seconds)

        return export_motions(
            inputs, robot, config, out, force=force, jobs=batch.jobs, ray_address=batch.ray, progress=progress
        )


def _print(result: ExportResult) -> None:
    from harmon.cli import say

    shown = console()
    clips = result.clips
    rate = ", ".join(sorted({f"{c.fps:g}" for c in clips}))
    shown.print(
        f"{result.out}: {result.format}, {len(clips)} clip(s), {result.frames} frames at {rate} fps in"
        f" {result.seconds:.1f} s; manifest: {result.out / 'manifest.json'}",
        markup=False,
    )
    for clip in clips[:SHOWN_CLIPS]:
        shown.print(f"  {clip.name}: {', '.join(clip.files)}", markup=False)
    if len(clips) > SHOWN_CLIPS:
        shown.print(f"  ... and {len(clips) - SHOWN_CLIPS} more (manifest.json lists them all)", markup=False)
    print_notes(f"skipped {name}: {reason}" for name, reason in result.skipped)
    for outcome in result.failed:
        say("failed", f"{outcome.motion}: {outcome.error}")
