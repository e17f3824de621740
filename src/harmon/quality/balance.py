"""Standing balance: the centre of mass over the support polygon of the feet on the floor.

Standing frames are those with both soles on the floor and still (lowest corner within
``STANDING_HEIGHT`` of it, centre slower than ``STANDING_SPEED``): walking is the walking
controller's balance, not a static one. For each, the whole-body centre of mass (URDF inertias) is projected on the floor and
compared with the convex hull of the sole corners touching it (``harmon.execute.balance``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import pinocchio as pin

from harmon.execute.balance import signed_margin, support_polygon
from harmon.quality.feet import sole_speed
from harmon.quality.sample import MotionSample

STANDING_HEIGHT = 0.02  # [m] both soles this close to the floor ...
STANDING_SPEED = 0.1  # [m/s] ... and this slow: a standing frame
CONTACT_HEIGHT = 0.02  # [m] sole corners this close support the robot (as in the execution stage)


@dataclass(frozen=True)
class BalanceQuality:
    standing_frames: int
    com_inside_share: float  # share of standing frames with the CoM over the support polygon
    com_margin_min_cm: float  # [cm] smallest distance inside the polygon's edge (negative: outside)

    def as_dict(self) -> dict:
        return asdict(self)


def balance_quality(sample: MotionSample) -> BalanceQuality:
    robot = sample.robot
    still = np.all(sole_speed(sample) < STANDING_SPEED, axis=1)
    standing = np.flatnonzero(np.all(sample.sole_height < STANDING_HEIGHT, axis=1) & still)
    margins = []
    data = robot.model.createData()
    for t in standing:
        polygon = support_polygon(sample.corners[t], CONTACT_HEIGHT)
        if polygon is None:
            continue
        com = pin.centerOfMass(robot.model, data, sample.q[t])
        margins.append(signed_margin(com[:2], polygon))
    m = np.array(margins)
    return BalanceQuality(
        standing_frames=len(standing),
        com_inside_share=float(np.mean(m > 0)) if len(m) else 1.0,
        com_margin_min_cm=float(100 * m.min()) if len(m) else float("nan"),
    )


__all__ = ["BalanceQuality", "balance_quality"]
