"""An IK inequality keeping every sole corner on or above the floor (z = 0).

Each corner ``p = p_f + R_f c`` of a foot frame ``f`` moves with ``dz = (J_z + r_y J_wx - r_x J_wy) dq``
(``r = R_f c``, Jacobian in world-aligned axes), so ``z + dz >= 0`` is one linear row per corner.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from pink.limits import Limit

from harmon.retarget.floor import sole_corner_offsets
from harmon.robots.model import RobotModel

GAIN = 0.5  # fraction of the distance to the floor a step may close


class FloorLimit(Limit):
    """No sole corner of the robot's feet may go below z = 0."""

    def __init__(self, model: pin.Model, robot: RobotModel) -> None:
        self.model = model
        self.frame_ids = [model.getFrameId(f) for f in robot.spec.foot_frames]
        self.corners = sole_corner_offsets(robot)  # (4, 3) in the foot frame

    def compute_qp_inequalities(self, configuration, dt: float):
        rows, bounds = [], []
        data = configuration.data
        for fid in self.frame_ids:
            placement = data.oMf[fid]
            jac = pin.getFrameJacobian(self.model, data, fid, pin.LOCAL_WORLD_ALIGNED)  # (6, nv)
            for corner in self.corners:
                r = placement.rotation @ corner
                z = placement.translation[2] + r[2]
                jz = jac[2] + r[1] * jac[3] - r[0] * jac[4]
                rows.append(-jz)
                bounds.append(GAIN * z if z > 0 else z)
        return np.array(rows), np.array(bounds)
