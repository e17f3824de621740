"""``harmon render``: a robot motion to a video, a labelled frame grid and single frames."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Any

import typer

from harmon.commands.common import ForceOpt, console, output_dir
from harmon.commands.flags import Configs, Part, takes
from harmon.commands.parts import RECALLED_ROBOT, RecalledRobot
from harmon.errors import InputError
from harmon.render.config import HUMAN_FILE, PLAN_FILE, RenderConfig


@takes(Part(RenderConfig, "Rendering"), RECALLED_ROBOT)
def run(
    input: Annotated[
        Path, typer.Argument(help="A motion.npz, or a folder holding one (e.g. a `harmon generate` output).")
    ],
    out: Annotated[
        Path, typer.Option("--out", help="Output folder; may be the input folder (only the render files are replaced).")
    ],
    force: ForceOpt = False,
    *,
    configs: Configs,
) -> None:
    """Render a robot motion: DIR/video.mp4, DIR/frames.png, DIR/frames/frame_XX.png, DIR/render.json."""
    from harmon.commands.progress import stage_progress
    from harmon.io.plan_file import read_plan
    from harmon.render.outputs import render_to_folder
    from harmon.robots.saved import open_motion

    config = configs.get(RenderConfig)
    saved = open_motion(input, configs.get(RecalledRobot).robot)  # the motion and the one robot every stage receives
    path, motion = saved.path, saved.motion
    if config.frames > motion.num_frames:
        raise InputError("--frames", f"{config.frames} frames asked, the motion has only {motion.num_frames}")
    beside_input = Path(os.path.abspath(out)).resolve() == path.parent.resolve()
    out = output_dir(out, force or beside_input, in_place=True)
    human = _human(config, path.parent, motion.fps)
    plan = read_plan(path.parent / PLAN_FILE) if config.sampling == "action" else None
    with stage_progress() as progress:
        report = (lambda done, total: progress("render", done, total)) if progress else None
        result = render_to_folder(
            motion, out, robot=saved.robot, **config.drawing(), human=human, progress=report, plan=plan
        )
    _print(result, motion)


def _human(config: RenderConfig, folder: Path, fps: float) -> Any:
    """The human motion to draw beside the robot (``--human``, or ``--with-human``'s file), or None."""
    from harmon.render.human import load_human_joints

    path = config.human
    if config.with_human and path is None:
        path = folder / HUMAN_FILE
        if not path.is_file():
            raise InputError(str(path), "--with-human needs the human joints beside the motion (or give --human PATH)")
    return load_human_joints(path, fps) if path is not None else None


def _print(result: Any, motion: Any) -> None:
    from rich.markup import escape

    shown = console()
    seconds = ", ".join(f"{k} {v:.2f}s" for k, v in result.seconds.items())
    shown.print(
        f"[bold]{escape(str(result.out_dir))}[/bold]: {motion.num_frames} motion frames at {motion.fps:g} fps; "
        f"frames {list(result.frame_indices)}; {seconds}"
    )
    if result.video:
        shown.print(f"  video: {result.video.name} ({result.video_frames} frames at {result.fps:g} fps)")
    shown.print(f"  grid: {result.grid.name}")
    shown.print(f"  frames: {', '.join(f'frames/{p.name}' for p in result.frames)}")
