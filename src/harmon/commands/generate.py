"""``harmon generate``: a description to a robot motion."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from harmon.commands.progress import stage_progress
from harmon.commands.summary import print_summary
from harmon.errors import InputError


class Generator(str, Enum):
    composer = "composer"
    library = "library"
    file = "file"


def generator_options(generator: str, library: Path | None, motion_file: Path | None) -> dict:
    """Backend options from the command-line flags; a missing required flag is an input error."""
    if generator == "library":
        if library is None:
            raise InputError("--library", "the library generator needs --library PATH (a folder of BVH or HumanML3D files)")
        return {"library": library}
    if generator == "file":
        if motion_file is None:
            raise InputError("--motion-file", "the file generator needs --motion-file PATH")
        return {"motion_file": motion_file}
    return {}


def run(
    text: Annotated[str, typer.Argument(help='What the robot should do, e.g. "a person waves with the right hand".')],
    out: Annotated[Path, typer.Option("--out", help="Output folder (replaced whole on success).")],
    generator: Annotated[Generator, typer.Option(help="Human-motion generator.")] = Generator.composer,
    library: Annotated[Path | None, typer.Option(help="Motion library folder, for --generator library.")] = None,
    motion_file: Annotated[Path | None, typer.Option(help="Motion file, for --generator file.")] = None,
    robot: Annotated[str, typer.Option(help="Registered robot name.")] = "gr1t1",
    seed: Annotated[int, typer.Option(help="Random seed; the same seed gives the same motion.")] = 0,
    duration: Annotated[float | None, typer.Option(help="Motion length in seconds (default: the generator's choice).")] = None,
    no_render: Annotated[bool, typer.Option("--no-render", help="Skip rendering the video and frames.")] = False,
    mode: Annotated[str, typer.Option(help="Editing: harmon (head, fingers, arm adjustment), retarget-only, vlm-only, no-head-finger, or none.")] = "harmon",
    llm: Annotated[str, typer.Option(help="Editing agents: offline (rules, no model), replay:DIR/agents, or a model name at an OpenAI-compatible endpoint (key from HARMON_LLM_API_KEY or OPENAI_API_KEY).")] = "offline",
    llm_base_url: Annotated[str | None, typer.Option(help="Base URL of the OpenAI-compatible endpoint (OpenAI, Gemini, Azure, vLLM, Ollama, llama.cpp).")] = None,
    primitives: Annotated[str, typer.Option(help="Wrist primitives: fixed (the paper's distances) or flexible (each command carries its distance).")] = "fixed",
    execute: Annotated[bool, typer.Option("--execute", help="Run the execution stage last: DIR/execute/ (locomotion commands, upper-body targets, exports).")] = False,
    sim: Annotated[bool, typer.Option("--sim", help="With --execute: check the motion in MuJoCo physics.")] = False,
    rate: Annotated[float, typer.Option(help="With --execute: control rate in Hz.")] = 50.0,
    robot_backend: Annotated[str, typer.Option(help="With --execute: robot backend (dry-run).")] = "dry-run",
) -> None:
    """Generate a robot motion from text: DIR/motion.npz, human_motion.npy, plan.json, report.json,
    video.mp4 and frames (unless --no-render), agents/ (the editing exchanges), execute/ (with --execute)."""
    from harmon.pipeline import EditOptions, ExecuteOptions, generate

    if duration is not None and not (0.5 <= duration <= 60.0):
        raise InputError("--duration", f"must be between 0.5 and 60 seconds, got {duration}")
    options = generator_options(generator.value, library, motion_file)
    with stage_progress() as progress:
        result = generate(
            text, out, generator=generator.value, robot=robot, seed=seed, duration=duration,
            render=not no_render, generator_options=options, progress=progress,
            edit=EditOptions(mode=mode, llm=llm, base_url=llm_base_url, primitives=primitives),
            execute=ExecuteOptions(rate=rate, sim=sim, backend=robot_backend) if execute else None,
        )  # fmt: skip
    print_summary(result)
