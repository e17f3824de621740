"""The interactive viewer: output folders in the browser (``harmon view``), and static exports."""

from harmon.view.runs import EditRound, Run, TimelineEntry, load_run, load_runs

__all__ = ["EditRound", "Run", "TimelineEntry", "load_run", "load_runs"]
