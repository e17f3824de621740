"""``execute/motion.pkl``: the whole-body motion as a GMR-style pickle for tracking policies.

A pickled ``dict`` with the keys read by GMR-based tracking code:

- ``fps`` (float) [Hz]: the control rate;
- ``root_pos`` (N, 3) [m]: root link (the pelvis on most robots) position in the world, z up;
- ``root_rot`` (N, 4): pelvis orientation, quaternion **xyzw** (scalar last, as GMR writes it);
- ``dof_pos`` (N, J) [rad]: every movable joint in the robot model's order (mimic joints included);
- ``local_body_pos`` (N, B, 3) [m]: each link's origin expressed in the pelvis frame;
- ``link_body_list`` (B,) list of str: the link names of ``local_body_pos``.

World frame: z up, floor z = 0, the robot facing +x at the first frame. The joint order is listed
in ``report.json`` under ``exports.joint_order``.
"""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pinocchio as pin

from harmon.geometry import wxyz_to_xyzw
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion


def link_names(robot: RobotModel) -> list[str]:
    """URDF links of the robot (Pinocchio body frames), in model order."""
    return [f.name for f in robot.model.frames if f.type == pin.FrameType.BODY]


def local_body_positions(robot: RobotModel, motion: RobotMotion, links: list[str]) -> np.ndarray:
    """(T, B, 3) [m] link origins in the pelvis frame (root at the origin, unrotated)."""
    joint_pos = robot.reorder(motion)
    zero = np.zeros((motion.num_frames, 3))
    ident = np.tile([1.0, 0.0, 0.0, 0.0], (motion.num_frames, 1))
    pos, _ = robot.frame_placements(robot.to_q(zero, ident, joint_pos), links)
    return pos


def write_gmr_pickle(robot: RobotModel, motion: RobotMotion, path: Path) -> Path:
    links = link_names(robot)
    data = {
        "fps": float(motion.fps),
        "root_pos": motion.root_pos.astype(np.float64),
        "root_rot": wxyz_to_xyzw(motion.root_quat).astype(np.float64),
        "dof_pos": robot.reorder(motion).astype(np.float64),
        "local_body_pos": local_body_positions(robot, motion, links),
        "link_body_list": links,
    }
    with open(path, "wb") as fh:
        pickle.dump(data, fh, protocol=pickle.HIGHEST_PROTOCOL)
    return path
