"""The interactive viewer: output folders in the browser (``harmon view``), and static exports."""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.lazy import lazy_exports

if TYPE_CHECKING:
    from harmon.view.runs import EditRound, Run, TimelineEntry, load_run, load_runs

_EXPORTS = {
    "EditRound": "harmon.view.runs",
    "Run": "harmon.view.runs",
    "TimelineEntry": "harmon.view.runs",
    "load_run": "harmon.view.runs",
    "load_runs": "harmon.view.runs",
}
__getattr__ = lazy_exports(__name__, _EXPORTS)

__all__ = ["EditRound", "Run", "TimelineEntry", "load_run", "load_runs"]
