"""Height of each sole above the floor along a motion (``harmon.robots.soles`` for the geometry)."""

from __future__ import annotations

import numpy as np

from harmon.evaluate.kinematics import MotionKinematics
from harmon.robots.soles import lowest_point


def sole_heights(kin: MotionKinematics) -> np.ndarray:
    """(T, 2) [m] height above the floor of the lowest point of the left and right sole."""
    spec = kin.robot.spec
    out = np.empty((kin.motion.num_frames, 2))
    for side, keypoint in enumerate(("left_foot", "right_foot")):
        pos, rot = kin.position(keypoint), kin.frame_rotation(keypoint)
        out[:, side] = lowest_point(kin.robot, spec.keypoints[keypoint], pos, rot)
    return out
