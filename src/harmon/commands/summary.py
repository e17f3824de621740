"""Printing what a run produced."""

from __future__ import annotations

from rich.console import Console
from rich.markup import escape

from harmon.pipeline import RunResult


def print_summary(result: RunResult) -> None:
    console = Console()
    report = result.report
    err = report.get("retarget", {}).get("keypoint_error", {})
    stages = ", ".join(f"{k} {v:.2f}s" for k, v in report.get("stages_s", {}).items())
    console.print(
        f"[bold]{escape(str(result.out))}[/bold]: {result.motion.num_frames} frames at {result.motion.fps:g} fps"
        f" on {result.motion.robot}; keypoint error mean {err.get('mean_cm', float('nan')):.1f} cm,"
        f" max {err.get('max_cm', float('nan')):.1f} cm; {stages}"
    )
    for name, path in sorted(result.files.items()):
        shown = path.name if path.parent == result.out else str(path)
        console.print(f"  {name}: {escape(shown)}")
