"""Command-line options shared by several commands (one definition, one help text).

Choices are ``Literal`` types of the library (``--help`` lists them, typer checks them); flags
show no value. Nothing heavy is imported here, so ``harmon --help`` stays fast.
"""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from harmon.choices import BackendName, EditMode, Primitives
from harmon.dynamics.config import DynamicsConfig, OnOff, field_help
from harmon.errors import InputError
from harmon.limits import MAX_DURATION_S, MIN_DURATION_S


class Generator(str, Enum):
    composer = "composer"
    library = "library"
    file = "file"
    mdm = "mdm"
    momask = "momask"


GeneratorOpt = Annotated[Generator, typer.Option(help="Human-motion generator.")]
LibraryOpt = Annotated[
    Path | None,
    typer.Option(help="Motion library folder (BVH or HumanML3D files with labels), for --generator library."),
]
MotionFileOpt = Annotated[Path | None, typer.Option(help="Motion file, for --generator file.")]
RobotOpt = Annotated[
    str,
    typer.Option(
        help="Robot: a built-in name (harmon robots) or the path of a robot spec (spec.toml).", metavar="NAME|SPEC"
    ),
]
RecalledRobotOpt = Annotated[  # for a command reading a motion folder: its report.json names the robot
    str | None,
    typer.Option(
        "--robot",
        help="Your robot's spec.toml, for a motion of your own robot (default: the one its report.json names).",
        metavar="SPEC",
    ),
]
SeedOpt = Annotated[int, typer.Option(help="Random seed; the same seed gives the same motion.npz, byte for byte.")]
DurationOpt = Annotated[
    float | None,
    typer.Option(
        help=f"Motion length in seconds, {MIN_DURATION_S:g} to {MAX_DURATION_S:g} (default: the generator's choice).",
        metavar="SECONDS",
    ),
]
ModeOpt = Annotated[
    EditMode,
    typer.Option(help="Editing: harmon (head, fingers, arm adjustment), or a baseline of the paper; none skips it."),
]
LlmOpt = Annotated[
    str,
    typer.Option(
        help="Editing agents: offline (rules, no model), replay:DIR/agents, or a model name at an OpenAI-compatible "
        "endpoint, also written openai:MODEL (key from HARMON_LLM_API_KEY or OPENAI_API_KEY).",
        metavar="offline|replay:DIR|MODEL",
    ),
]
LlmBaseUrlOpt = Annotated[
    str | None,
    typer.Option(
        help="Base URL of the OpenAI-compatible endpoint (OpenAI, Gemini, Azure, vLLM, Ollama, llama.cpp), with a model.",
        metavar="URL",
    ),
]
BackendOpt = Annotated[
    BackendName, typer.Option(help="Where the stream goes: dry-run checks and logs it, grx sends it to a GR1.")
]
DynamicsOpt = Annotated[  # DynamicsConfig.dynamics
    OnOff, typer.Option("--dynamics", help=field_help(DynamicsConfig, "dynamics"), metavar="on|off")
]
PrimitivesOpt = Annotated[
    Primitives,
    typer.Option(help="Wrist primitives: fixed (the paper's distances) or flexible (each command its distance)."),
]


ModelOpt = Annotated[
    Path | None, typer.Option(help="MDM checkpoint PATH/model000XXXXXX.pt (args.json beside it), for --generator mdm.")
]
CheckpointsOpt = Annotated[
    Path | None, typer.Option(help="MoMask's checkpoints folder PATH/checkpoints/t2m, for --generator momask.")
]
ModelNameOpt = Annotated[
    str | None,
    typer.Option(help="MoMask masked-transformer folder (default t2m_nlayer8_nhead6_ld384_ff1024_cdp0.1_rvq6ns)."),
]
ResNameOpt = Annotated[
    str | None,
    typer.Option(help="MoMask residual-transformer folder (default tres_nlayer8_ld384_ff1024_rvq6ns_cdp0.2_sw)."),
]
ClipOpt = Annotated[
    Path | None, typer.Option(help="OpenAI's CLIP ViT-B-32.pt, for mdm and momask (default ~/.cache/clip/ViT-B-32.pt).")
]
StepsOpt = Annotated[
    int | None,
    typer.Option(help="mdm: diffusion steps, respaced (default the checkpoint's); momask: masked steps (18)."),
]
GuidanceOpt = Annotated[
    float | None, typer.Option(help="Classifier-free guidance scale (mdm 2.5, momask 4; 1 turns it off).")
]
DeviceOpt = Annotated[str | None, typer.Option(help="cpu or cuda, for mdm and momask (default cuda when available).")]
Humanml3dOpt = Annotated[
    Path | None,
    typer.Option(
        help="Folder with HumanML3D Mean.npy and Std.npy, for mdm (default beside the checkpoint, or MDM's dataset/HumanML3D)."
    ),
]


def learned_options(generator: str, **values: object) -> dict:
    """The learned generators' options that were given (mdm needs --model, momask --checkpoints)."""
    if generator == "mdm" and values.get("model") is None:
        raise InputError("--model", "the mdm generator needs --model PATH/model000XXXXXX.pt (args.json beside it)")
    if generator == "momask" and values.get("checkpoints") is None:
        raise InputError("--checkpoints", "the momask generator needs --checkpoints PATH/checkpoints/t2m")
    if generator not in ("mdm", "momask"):
        return {}
    return {key: value for key, value in values.items() if value is not None}


def generator_options(generator: str, library: Path | None, motion_file: Path | None) -> dict:
    """Backend options from the command-line flags; a missing required flag is an input error."""
    if generator == "library":
        if library is None:
            raise InputError(
                "--library", "the library generator needs --library PATH (a folder of BVH or HumanML3D files)"
            )
        return {"library": library}
    if generator == "file":
        if motion_file is None:
            raise InputError("--motion-file", "the file generator needs --motion-file PATH")
        return {"motion_file": motion_file}
    return {}


def check_duration(duration: float | None) -> None:
    if duration is not None and not (MIN_DURATION_S <= duration <= MAX_DURATION_S):
        raise InputError(
            "--duration", f"must be between {MIN_DURATION_S:g} and {MAX_DURATION_S:g} seconds, got {duration:g}"
        )
