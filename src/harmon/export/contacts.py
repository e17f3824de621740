"""Foot contact labels of a motion: a foot touches the floor while its sole is low and nearly still.

The sole's lowest point comes from the foot's collision primitives (``harmon.robots.soles``, the
same geometry ``MotionKinematics.sole_height`` and every stage put on the floor) and "low" is the
threshold table's ``GROUND_HEIGHT``; the speed is the foot frame's, by central differences. Only
the two foot frames are placed (a full ``MotionKinematics`` sweep places every named frame and
costs about eight times as much here).
"""

from __future__ import annotations

import numpy as np

from harmon.export.velocity import vector_rate
from harmon.kinematics import FEET
from harmon.robots.model import RobotModel
from harmon.robots.soles import lowest_point
from harmon.thresholds import GROUND_HEIGHT
from harmon.types import RobotMotion

CONTACT_SPEED = 0.15  # [m/s] fastest foot frame that still counts as planted


def foot_contacts(robot: RobotModel, motion: RobotMotion) -> dict[str, np.ndarray]:
    """Foot link -> (T,) bool, for the left and right foot of the spec's keypoints."""
    links = [robot.spec.keypoints[f] for f in FEET]
    pos, rot = robot.motion_frames(motion, links)  # (T, 2, 3), (T, 2, 3, 3)
    out = {}
    for k, link in enumerate(links):
        height = lowest_point(robot, link, pos[:, k], rot[:, k])
        speed = np.linalg.norm(vector_rate(pos[:, k], motion.fps), axis=-1)
        out[link] = (height <= GROUND_HEIGHT) & (speed <= CONTACT_SPEED)
    return out


def carrying_body(robot: RobotModel, link: str, bodies: tuple[str, ...]) -> str:
    """The body of ``bodies`` that carries URDF ``link``: the link itself or its nearest ancestor
    (a link fixed to its parent is merged into it)."""
    return next(b for b in robot.tree.path_links(link) if b in bodies)


__all__ = ["CONTACT_SPEED", "carrying_body", "foot_contacts"]
