"""``harmon retarget``: a human motion file (or a dataset of them) onto the robot."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from harmon.batch.tasks import BatchConfig
from harmon.commands.common import ForceOpt, output_dir, print_notes
from harmon.commands.flags import Configs, Part, takes
from harmon.commands.parts import ROBOT, RobotChoice
from harmon.commands.progress import stage_progress
from harmon.configs import When
from harmon.motion.importers.config import ImportConfig


def is_batch(spec: Path) -> bool:
    """A folder or a glob pattern (a single existing file is not a batch)."""
    return spec.is_dir() or (not spec.exists() and any(c in str(spec) for c in "*?["))


BATCH = Part(
    BatchConfig,
    "Batch",
    when=When("input", test=is_batch, text="to a batch (a folder or a glob of motion files)"),
)


@takes(ROBOT, Part(ImportConfig, "Input"), BATCH)
def run(
    input: Annotated[
        Path,
        typer.Argument(
            help="Motion file: BVH, HumanML3D .npy (joints or 263-dim), MDM results.npy, AMASS .npz; or a folder or"
            " a quoted glob of them (a batch: one folder per input in OUT, OUT/index.jsonl, resumable)."
        ),
    ],
    out: Annotated[Path, typer.Option("--out", help="Output folder (replaced whole on success).")],
    force: ForceOpt = False,
    *,
    configs: Configs,
) -> None:
    """Retarget a human motion file onto the robot: writes DIR/motion.npz, human_motion.npy, report.json and
    config.json. An option the input's format does not use is refused."""
    from harmon.commands.summary import print_summary
    from harmon.pipeline import retarget_file
    from harmon.robots import load_robot

    model = load_robot(configs.get(RobotChoice).robot)  # the one robot every stage receives
    source = configs.get(ImportConfig)
    batch = configs.optional(BatchConfig)
    if batch is not None:
        from harmon.commands.batch import run_batch_command

        out = output_dir(out, force, in_place=True)  # a batch adds to OUT (resumable); its folders are its own
        run_batch_command(input, out, model.reference, source, batch)
        return
    out = output_dir(out, force, inputs=[input, *configs.inputs()])
    with stage_progress() as progress:
        result = retarget_file(input, out, robot=model, **source.keywords(), progress=progress, force=force)
    print_summary(result)
    print_notes(result.notes)
