"""``harmon execute``: a robot motion to walking commands, safe joint targets, checks and exports."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from harmon.commands.common import ForceOpt, only_with, output_dir
from harmon.commands.options import BackendOpt, RecalledRobotOpt


def run(
    ctx: typer.Context,
    motion_dir: Annotated[Path, typer.Argument(help="Folder holding motion.npz (or the motion.npz file itself).")],
    out: Annotated[
        Path, typer.Option("--out", help="Output folder; DIR/execute/ is written (replaced whole on success).")
    ],
    rate: Annotated[float, typer.Option(help="Control rate of commands and targets [Hz].", metavar="HZ")] = 50.0,
    sim: Annotated[
        bool, typer.Option("--sim", help="Play the targets in a MuJoCo simulation and render it.", metavar="")
    ] = False,
    no_video: Annotated[
        bool, typer.Option("--no-video", help="With --sim: skip the simulation video.", metavar="")
    ] = False,
    sim_base: Annotated[
        str,
        typer.Option(
            "--sim-base",
            help="With --sim: 'free' (on its own feet, whole-body controller) or 'welded' (kinematic playback).",
            metavar="free|welded",
        ),
    ] = "free",
    robot_backend: BackendOpt = "dry-run",
    grx_server: Annotated[
        str, typer.Option(help="IP address of the robot's grx server (grx backend).", metavar="HOST")
    ] = "localhost",
    grx_namespace: Annotated[
        str, typer.Option(help="Zenoh namespace of the robot (grx backend).", metavar="NAME")
    ] = "gr",
    robot: RecalledRobotOpt = None,
    force: ForceOpt = False,
) -> None:
    """Split a motion into walking commands and upper-body targets inside the safety envelope; write DIR/execute/."""
    from harmon.commands.progress import stage_progress
    from harmon.execute import execute_motion
    from harmon.execute.simulate import SimConfig
    from harmon.execute.stage import EXECUTE_DIR, check_options
    from harmon.io.motion_file import load_robot_motion, resolve_motion_path
    from harmon.robots.registry import recall_robot

    only_with(ctx, sim, "with --sim", "no_video", "sim_base")
    sim_config = SimConfig(base=sim_base)
    only_with(ctx, robot_backend == "grx", "with --robot-backend grx", "grx_server", "grx_namespace")
    check_options(robot_backend, rate)
    motion = load_robot_motion(motion_dir)
    recall_robot(motion.robot, resolve_motion_path(motion_dir).parent, robot)
    output_dir(out, True, in_place=True)  # OUT must be a folder (it stays; only OUT/execute is replaced)
    output_dir(Path(out) / EXECUTE_DIR, force)
    options = {"server_ip": grx_server, "namespace": grx_namespace} if robot_backend == "grx" else {}
    with stage_progress() as progress:
        result = execute_motion(
            motion,
            out,
            rate=rate,
            sim=sim,
            backend=robot_backend,
            video=not no_video,
            backend_options=options,
            progress=progress,
            force=force,
            sim_config=sim_config,
        )
    _print(result)


def _print(result: Any) -> None:
    from rich.console import Console
    from rich.markup import escape

    console = Console()
    rep = result.report
    loco, safety = rep["locomotion"], rep["safety"]
    walk = sum(1 for s in loco["segments"] if s["mode"] == "walk")
    console.print(
        f"[bold]{escape(str(result.out_dir))}[/bold]: {safety['time_scaling']['ticks']} ticks at {rep['rate_hz']:g} Hz"
        f" ({safety['time_scaling']['execution_duration_s']:.2f} s, slow-down up to {safety['time_scaling']['max_slowdown']:.2f}x),"
        f" {walk} walking segment(s); path error {loco['path_error_max_cm']:.1f} cm, heading {loco['heading_error_max_deg']:.1f} deg"
    )
    console.print(
        f"  source limit violations {len(safety['input_violations'])}, clamped joints {len(safety['repairs'])},"
        f" exported violations {len(safety['exported_violations'])};"
        f" self-collision frames {rep['self_collisions']['frames_in_collision']}/{rep['self_collisions']['frames_checked']}"
    )
    if "sim" in rep:
        console.print(f"  simulation ({rep['sim']['base']} base): {escape(rep['sim']['outcome'])}")
    if "simulation" in rep:
        rms = rep["simulation"]["tracking_rms_deg"]
        console.print("  simulation tracking RMS (deg): " + ", ".join(f"{g} {v:.2f}" for g, v in rms.items()))
    backend = rep["backend"]
    console.print(
        f"  backend {backend['backend']}: {backend['stream']['ticks']} ticks, problems {backend.get('problems', 0)}"
    )
    for name, path in sorted(result.files.items()):
        console.print(f"  {name}: {escape(str(path.relative_to(result.out_dir)))}")
