"""``execute/motion.csv``: one line per frame, the layout common whole-body tracking code reads.

No header. Each row: root position ``x, y, z`` [m], root quaternion ``qx, qy, qz, qw``
(**xyzw**), then every movable joint [rad] in the robot model's order (mimic joints included;
the order is listed in ``report.json`` under ``exports.joint_order``). Rows are at the control
rate (``report.json`` ``exports.motion_csv_fps``). World frame: z up, floor z = 0, the robot
facing +x at the first frame.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from harmon.geometry import wxyz_to_xyzw
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion


def csv_rows(motion: RobotMotion, robot: RobotModel) -> np.ndarray:
    """(T, 7 + J) rows: position, xyzw quaternion, joints in the robot model's order."""
    return np.column_stack([motion.root_pos, wxyz_to_xyzw(motion.root_quat), robot.reorder(motion)])


def write_motion_csv(robot: RobotModel, motion: RobotMotion, path: Path, fmt: str = "%.8f") -> Path:
    np.savetxt(path, csv_rows(motion, robot), delimiter=",", fmt=fmt)
    return path
