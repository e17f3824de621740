"""Writers of the files in ``DIR/execute/``; each module documents its format."""

from __future__ import annotations

from pathlib import Path

from harmon.execute.exporters.gmr_pickle import write_gmr_pickle
from harmon.execute.exporters.locomotion_json import read_locomotion, write_locomotion
from harmon.execute.exporters.motion_csv import write_motion_csv
from harmon.execute.exporters.upper_body_files import read_upper_body, write_upper_body
from harmon.execute.plan import ExecutionPlan
from harmon.robots.model import RobotModel

__all__ = ["export_plan", "read_locomotion", "read_upper_body"]


def export_plan(plan: ExecutionPlan, robot: RobotModel, out: Path) -> dict[str, Path]:
    """Write every export of ``plan`` into the folder ``out``; returns name -> path."""
    out.mkdir(parents=True, exist_ok=True)
    motion = plan.whole_body_motion()
    npz, csv = write_upper_body(plan.upper_body, out / "upper_body.npz", out / "upper_body.csv")
    return {
        "locomotion": write_locomotion(plan.locomotion, plan.timeline, out / "locomotion.json"),
        "upper_body_npz": npz,
        "upper_body_csv": csv,
        "gmr_pickle": write_gmr_pickle(robot, motion, out / "motion.pkl"),
        "motion_csv": write_motion_csv(robot, motion, out / "motion.csv"),
    }
