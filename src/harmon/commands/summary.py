"""Printing what a run produced."""

from __future__ import annotations

from typing import Any

from rich.markup import escape

from harmon.commands.common import console
from harmon.commands.measured import against
from harmon.pipeline import RunResult


def quality_line(quality: dict[str, Any]) -> str:
    """ "quality: 9 / 10 checks pass, 1 skipped; failed: ..." from report.json's ``retarget.quality``."""
    checks = quality["checks"]
    ran = [c for c in checks if c["passed"] is not None]
    failed = [c for c in ran if c["passed"] is False]
    skipped = len(checks) - len(ran)
    line = f"quality: {len(ran) - len(failed)} / {len(ran)} checks pass" + (f", {skipped} skipped" if skipped else "")
    shown = "; ".join(f"{c['metric']} {against(c['value'], c['op'], c['threshold'])}" for c in failed)
    return line + (f"; failed: {shown}" if failed else "")


def print_summary(result: RunResult) -> None:
    shown = console()
    report = result.report
    err = report.get("retarget", {}).get("keypoint_error", {})
    stages = ", ".join(f"{k} {v:.2f}s" for k, v in report.get("stages_s", {}).items())
    shown.print(
        f"[bold]{escape(str(result.out))}[/bold]: {result.motion.num_frames} frames at {result.motion.fps:g} fps"
        f" on {escape(result.motion.robot)}; keypoint error mean {err.get('mean_cm', float('nan')):.1f} cm,"
        f" max {err.get('max_cm', float('nan')):.1f} cm; {stages}"
    )
    quality = report.get("retarget", {}).get("quality")
    if quality:
        shown.print("  " + escape(quality_line(quality)))
    for name, path in sorted(result.files.items()):
        where = path.name if path.parent == result.out else str(path)
        shown.print(f"  {name}: {escape(where)}")
