"""``harmon retarget``: a human motion file onto the robot."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from harmon.commands.common import ForceOpt, output_dir
from harmon.commands.options import RobotOpt
from harmon.commands.progress import stage_progress


class Format(str, Enum):
    auto = "auto"
    bvh = "bvh"
    humanml3d = "humanml3d"
    hml263 = "hml263"
    mdm = "mdm"
    amass = "amass"


def run(
    input: Annotated[
        Path, typer.Argument(help="Motion file: BVH, HumanML3D .npy (joints or 263-dim), MDM results.npy, AMASS .npz.")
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
    force: ForceOpt = False,
) -> None:
    """Retarget a human motion file onto the robot: writes DIR/motion.npz, human_motion.npy, report.json and
    config.json. An option the input's format does not use is refused."""
    from harmon.commands.summary import print_summary
    from harmon.pipeline import retarget_file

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
        )
    print_summary(result)
