"""``harmon robot init URDF --out spec.toml`` and ``harmon robot check SPEC``: a user's own robot."""

from __future__ import annotations

import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape

from harmon.commands.common import console
from harmon.commands.flags import Configs, Part, takes
from harmon.configs import option

app = typer.Typer(
    help="Describe your own robot: init writes a spec from its URDF, check validates one.", no_args_is_help=True
)


def _write_atomically(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


@dataclass(frozen=True)
class InitConfig:
    """What ``harmon robot init`` cannot read from the URDF."""

    name: str | None = option(None, help="Robot name in motions and reports (default: from the URDF).")


@app.command("init")
@takes(Part(InitConfig, "Spec"))
def init(
    urdf: Annotated[Path, typer.Argument(help="The robot's URDF (its meshes by relative path or package://).")],
    out: Annotated[Path, typer.Option("--out", help="Spec file to write (the URDF is named relative to it).")],
    *,
    configs: Configs,
) -> None:
    """Write a complete, commented robot spec inferred from URDF; guesses are marked, undecided fields left empty."""
    from harmon.errors import InputError
    from harmon.robots.infer.spec import infer_spec
    from harmon.robots.infer.toml_text import spec_text

    if not urdf.is_file():
        raise InputError(str(urdf), "no such URDF file")
    if out.suffix != ".toml":
        raise InputError("--out", f"the spec file must end in .toml, got {out}")
    draft = infer_spec(urdf, out, configs.get(InitConfig).name)
    header = [
        f"Harmon robot spec (version 2) written by `harmon robot init` from {urdf.name}.",
        "Lines marked 'guess:' rest on a rule of thumb: check them (`harmon robot check`, `harmon render`).",
        "Lines marked 'undecided:' could not be read from the URDF: fill those fields in.",
        *([""] + [f"note: {n}" for n in draft.notes] if draft.notes else []),
        *([""] + [f"warning: {w}" for w in draft.warnings] if draft.warnings else []),
    ]
    _write_atomically(out, spec_text(draft, header))
    shown = console()
    groups = draft.values["groups"]
    sizes = ", ".join(f"{g} {len(j)}" for g, j in groups.items() if j)
    hands = ", ".join(f"{s}: {', '.join(h['fingers'])}" for s, h in draft.values.get("hands", {}).items()) or "none"
    shown.print(
        f"[bold]{escape(str(out))}[/bold]: robot {escape(repr(draft.values['name']))}; groups (DoF) {sizes}; fingers {escape(hands)}"
    )
    shown.print(f"  {len(draft.guesses)} guesses marked; check with: harmon robot check {escape(str(out))}")
    for note in draft.notes:
        shown.print(f"  note: {note}", markup=False)
    for field, why in draft.undecided.items():
        print(f"harmon: undecided: {field}: {why}", file=sys.stderr)
    for warning in draft.warnings:
        print(f"harmon: warning: {warning}", file=sys.stderr)


@app.command("check")
def check(
    spec: Annotated[str, typer.Argument(help="A robot spec file (spec.toml) or a built-in robot name.")],
) -> None:
    """Validate a robot spec against its URDF and report what the robot can do; a problem exits with code 2."""
    from harmon.errors import HarmonError
    from harmon.robots import load_robot
    from harmon.robots.check import check_robot

    robot = load_robot(spec)
    report = check_robot(robot)
    shown = console()
    shown.print(f"[bold]{escape(robot.spec.name)}[/bold] ({escape(robot.spec.title or robot.spec.label)})")
    for what, text in report.facts:
        shown.print(f"  {what}: {text}", markup=False)
    if not report.ok:
        more = f" (and {len(report.problems) - 1} more)" if len(report.problems) > 1 else ""
        for problem in report.problems[1:]:
            shown.print(f"  problem: {problem}", markup=False)
        raise HarmonError(f"{robot.spec.label}: {report.problems[0]}{more}")
    shown.print("  spec OK")
