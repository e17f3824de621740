"""``harmon retarget``: a human motion file onto the robot."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from harmon.commands.progress import stage_progress
from harmon.commands.summary import print_summary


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
    robot: Annotated[
        str, typer.Option(help="Robot: a built-in name (harmon robots) or the path of a robot spec (spec.toml).")
    ] = "gr1t1",
    format: Annotated[Format, typer.Option("--format", help="Input format; auto detects it.")] = Format.auto,
    sample: Annotated[int, typer.Option(help="Sample index in an MDM results.npy.")] = 0,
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
        float | None, typer.Option(help="Frame rate, for formats that do not store it (HumanML3D: 20).")
    ] = None,
) -> None:
    """Retarget a human motion file onto the robot: writes DIR/motion.npz and DIR/report.json."""
    from harmon.pipeline import retarget_file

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
        )
    print_summary(result)
