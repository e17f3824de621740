"""``harmon execute``: a robot motion to walking commands, safe joint targets, checks and exports."""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path
from typing import Annotated, Any

import typer

from harmon.commands.common import ForceOpt, console, output_dir
from harmon.commands.flags import Configs, Part, takes
from harmon.commands.parts import RECALLED_ROBOT, RecalledRobot
from harmon.configs import When
from harmon.execute.config import ExecuteConfig, GrxConfig

GRX = Part(GrxConfig, "GRx backend", when=When("backend", ("grx",), text="with --robot-backend grx"))


@takes(Part(ExecuteConfig, "Execution"), GRX, RECALLED_ROBOT)
def run(
    motion_dir: Annotated[Path, typer.Argument(help="Folder holding motion.npz (or the motion.npz file itself).")],
    out: Annotated[
        Path, typer.Option("--out", help="Output folder; DIR/execute/ is written (replaced whole on success).")
    ],
    force: ForceOpt = False,
    *,
    configs: Configs,
) -> None:
    """Split a motion into walking commands and upper-body targets inside the safety envelope; write DIR/execute/."""
    from harmon.commands.progress import stage_progress
    from harmon.execute import execute_motion
    from harmon.execute.simulate import SimConfig
    from harmon.execute.stage import EXECUTE_DIR
    from harmon.robots.saved import open_motion

    config, grx = configs.get(ExecuteConfig), configs.optional(GrxConfig)
    saved = open_motion(
        motion_dir, configs.get(RecalledRobot).robot
    )  # the motion and the one robot every stage receives
    output_dir(out, True, in_place=True)  # OUT must be a folder (it stays; only OUT/execute is replaced)
    output_dir(Path(out) / EXECUTE_DIR, force)
    with stage_progress() as progress:
        result = execute_motion(
            saved.motion,
            out,
            robot=saved.robot,
            rate=config.rate,
            sim=config.sim,
            backend=config.backend,
            video=config.video,
            backend_options=asdict(grx) if grx is not None else {},
            progress=progress,
            force=force,
            sim_config=SimConfig(base=config.sim_base),
        )
    _print(result)


def _print(result: Any) -> None:
    from rich.markup import escape

    shown = console()
    rep = result.report
    loco, safety = rep["locomotion"], rep["safety"]
    walk = sum(1 for s in loco["segments"] if s["mode"] == "walk")
    shown.print(
        f"[bold]{escape(str(result.out_dir))}[/bold]: {safety['time_scaling']['ticks']} ticks at {rep['rate_hz']:g} Hz"
        f" ({safety['time_scaling']['execution_duration_s']:.2f} s, slow-down up to {safety['time_scaling']['max_slowdown']:.2f}x),"
        f" {walk} walking segment(s); path error {loco['path_error_max_cm']:.1f} cm, heading {loco['heading_error_max_deg']:.1f} deg"
    )
    shown.print(
        f"  source limit violations {len(safety['input_violations'])}, clamped joints {len(safety['repairs'])},"
        f" exported violations {len(safety['exported_violations'])};"
        f" self-collision frames {rep['self_collisions']['frames_in_collision']}/{rep['self_collisions']['frames_checked']}"
    )
    if "sim" in rep:
        shown.print(f"  simulation ({rep['sim']['base']} base): {escape(rep['sim']['outcome'])}")
    if "simulation" in rep:
        rms = rep["simulation"]["tracking_rms_deg"]
        shown.print("  simulation tracking RMS (deg): " + ", ".join(f"{g} {v:.2f}" for g, v in rms.items()))
    backend = rep["backend"]
    shown.print(
        f"  backend {backend['backend']}: {backend['stream']['ticks']} ticks, problems {backend.get('problems', 0)}"
    )
    for name, path in sorted(result.files.items()):
        shown.print(f"  {name}: {escape(str(path.relative_to(result.out_dir)))}")
