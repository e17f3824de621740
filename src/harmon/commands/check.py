"""``harmon check``: the quality metrics of a robot motion, pass or fail against documented thresholds."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.markup import escape
from rich.table import Table

from harmon.commands.common import console
from harmon.commands.flags import Configs, Part, takes
from harmon.commands.measured import beside
from harmon.commands.parts import RECALLED_ROBOT, RecalledRobot
from harmon.configs import option


@dataclass(frozen=True)
class CheckConfig:
    """Which metrics ``harmon check`` measures."""

    no_collisions: bool = option(False, help="Skip the self-collision check (the slowest metric).")


@takes(Part(CheckConfig, "Checks"), RECALLED_ROBOT)
def run(
    motion_dir: Annotated[Path, typer.Argument(help="Folder holding motion.npz (or the motion.npz file itself).")],
    *,
    configs: Configs,
) -> None:
    """Foot sliding, penetration, self-collision, joint limits, accelerations, tracking and balance of a
    motion.npz (ours or imported); exit 1 when a metric fails its threshold."""
    from harmon.quality import assess_saved
    from harmon.robots.saved import open_motion

    saved = open_motion(motion_dir, configs.get(RecalledRobot).robot)  # the motion and the robot every metric receives
    quality, human = assess_saved(saved, collisions=not configs.get(CheckConfig).no_collisions)
    motion = saved.motion
    shown = console()
    table = Table(title=escape(f"{motion_dir}: {motion.num_frames} frames at {motion.fps:g} fps on {motion.robot}"))
    for column in ("metric", "value", "threshold", "result"):
        table.add_column(column)
    for check in quality.checks:
        table.add_row(*_row(check))
    shown.print(table)
    if human is None:
        shown.print("no human_motion.npy with as many frames beside the motion: tracking metrics skipped")
    shown.print(tally(quality.checks))
    if quality.failed:
        raise typer.Exit(code=1)


def _row(check: Any) -> tuple[str, str, str, str]:
    t = check.threshold
    value = "n/a" if check.value is None else f"{beside(check.value, t.value)} {t.unit}".strip()
    result = {None: "[dim]skipped[/dim]", True: "[green]pass[/green]", False: "[red]FAIL[/red]"}[check.passed]
    return t.metric, value, f"{t.op} {t.value:g} {t.unit}".strip(), result


def tally(checks: Any) -> str:
    """ "9 / 9 checks pass, 2 skipped": skipped checks are neither passed nor failed."""
    ran = [c for c in checks if c.passed is not None]
    skipped = len(checks) - len(ran)
    passed = sum(c.passed is True for c in ran)
    return f"{passed} / {len(ran)} checks pass" + (f", {skipped} skipped" if skipped else "")
