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
    quality = report.get("quality")
    if quality:
        checks = quality["checks"]
        failed = [c for c in checks if c["passed"] is False]
        shown = "; ".join(f"{c['metric']} {c['value']:.3g} (limit {c['op']} {c['threshold']:g})" for c in failed)
        console.print(
            f"  quality: {len(checks) - len(failed)} / {len(checks)} checks pass"
            + (f"; failed: {shown}" if failed else "")
        )
    for name, path in sorted(result.files.items()):
        shown = path.name if path.parent == result.out else str(path)
        console.print(f"  {name}: {escape(shown)}")
