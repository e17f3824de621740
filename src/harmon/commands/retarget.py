"""``harmon retarget``: a human motion file onto the robot."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from harmon.commands.common import ForceOpt, only_with, output_dir, print_notes
from harmon.commands.options import DynamicsOpt, RobotOpt
from harmon.commands.progress import stage_progress


class Format(str, Enum):
    auto = "auto"
    bvh = "bvh"
    humanml3d = "humanml3d"
    hml263 = "hml263"
    mdm = "mdm"
    amass = "amass"


def run(
    ctx: typer.Context,
    input: Annotated[
        Path,
        typer.Argument(
            help="Motion file: BVH, HumanML3D .npy (joints or 263-dim), MDM results.npy, AMASS .npz; or a folder or"
            " a quoted glob of them (a batch: one folder per input in OUT, OUT/index.jsonl, resumable)."
        ),
    ],
    out: Annotated[Path, typer.Option("--out", help="Output folder (replaced whole on success).")],
    robot: RobotOpt = "gr1t1",
    format: Annotated[Format, typer.Option("--format", help="Input format; auto detects it.")] = Format.auto,
    sample: Annotated[
        int | None, typer.Option(help="Sample index in an MDM results.npy (default 0); MDM input only.", metavar="N")
    ] = None,
    smpl_model: Annotated[
        Path | None,
        typer.Option(
            help="SMPL model .npz (v_template, shapedirs, J_regressor, kintree_table) for AMASS input and shape fitting."
        ),
    ] = None,
    bvh_map: Annotated[
        Path | None,
        typer.Option(help="JSON mapping SMPL joint names to BVH joint names, for BVH skeletons without a preset."),
    ] = None,
    fps: Annotated[
        float | None,
        typer.Option(help="Frame rate [Hz] overriding the file's (HumanML3D and MDM store none: 20).", metavar="HZ"),
    ] = None,
    jobs: Annotated[int, typer.Option(min=1, help="Batch: local worker processes.")] = 1,
    ray: Annotated[
        str | None,
        typer.Option(help="Batch: run on Ray; a head address (HOST:6379), auto (this machine's cluster) or local."),
    ] = None,
    dynamics: DynamicsOpt = "on",
    force: ForceOpt = False,
) -> None:
    """Retarget a human motion file onto the robot: writes DIR/motion.npz, human_motion.npy, report.json and
    config.json. An option the input's format does not use is refused."""
    from harmon.commands.batch import is_batch, run_batch_command
    from harmon.commands.summary import print_summary
    from harmon.dynamics import DynamicsConfig
    from harmon.pipeline import retarget_file

    batch = is_batch(input)
    only_with(ctx, batch, "to a batch (a folder or a glob of motion files)", "jobs", "ray")
    if batch:
        from harmon.batch import BatchOptions

        out = output_dir(out, force, in_place=True)  # a batch adds to OUT (resumable); its folders are its own
        options = BatchOptions(
            robot=str(Path(robot).resolve()) if Path(robot).is_file() else robot,  # workers may run elsewhere
            format=format.value,
            sample=sample,
            smpl_model=str(smpl_model.resolve()) if smpl_model else None,
            bvh_map=str(bvh_map.resolve()) if bvh_map else None,
            fps=fps,
            dynamics=dynamics,
        )
        run_batch_command(input, out, options, jobs, ray)
        return
    out = output_dir(out, force, inputs=[input, smpl_model, bvh_map])
    with stage_progress() as progress:
        result = retarget_file(
            input,
            out,
            robot=robot,
            format=format.value,
            sample=sample,
            smpl_model=smpl_model,
            bvh_map=bvh_map,
            fps=fps,
            progress=progress,
            force=force,
            dynamics=DynamicsConfig(dynamics=dynamics),
        )
    print_summary(result)
    print_notes(result.notes)
