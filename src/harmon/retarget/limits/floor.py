"""An IK inequality keeping every sole corner on or above the floor (z = 0), or a given height.

A corner ``p = p_f + R_f c`` of a foot frame ``f`` moves with ``dz = (J_z + r_y J_wx - r_x J_wy) dq``
(``r = R_f c``, Jacobians in world-aligned axes), so ``z + dz >= 0`` is one linear row per corner.
The values are ``heights - z`` (feasible where ``<= 0``): a corner above its least height may close
``gain`` of the gap in one step, one below it must come back up by ``gain`` of the gap at once (at
the floor itself, all of it). The least heights (2,) [m] per foot are the frame's
``targets.clearance``: zero for a foot in contact, a swinging foot's clearance otherwise.
"""

from __future__ import annotations

import numpy as np

from harmon.retarget.context import FrameContext
from harmon.retarget.floor import sole_corner_offsets
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits.base import Limit
from harmon.robots.model import RobotModel


class FloorLimit(Limit):
    """No sole corner of the robot's feet may go below z = 0, nor a swinging one below its clearance."""

    name = "floor"

    def __init__(self, kinematics: FrameKinematics, robot: RobotModel, gain: float) -> None:
        self.rows = np.array([kinematics.index(f) for f in robot.spec.foot_frames])  # (2,) feet
        self.corners = sole_corner_offsets(robot)  # (4, 3) [m] in the foot frame
        self.gain = gain

    def moved_by(self, kinematics: FrameKinematics) -> np.ndarray:
        """The floating base and the legs: what moves the feet."""
        return np.asarray(kinematics.support[self.rows].any(axis=0))

    def _arms(self, kinematics: FrameKinematics) -> np.ndarray:
        """(2, 4, 3) [m] corners relative to their foot frame, in world axes."""
        return np.einsum("fij,kj->fki", kinematics.rot[self.rows], self.corners)

    def values(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        z = kinematics.pos[self.rows, 2][:, None] + self._arms(kinematics)[..., 2]  # (2, 4)
        least = frame.targets.clearance[frame.t][:, None]  # (2, 1) [m]
        return (least - z).ravel()  # (8,)

    def compute_qp_inequalities(
        self, kinematics: FrameKinematics, frame: FrameContext
    ) -> tuple[np.ndarray, np.ndarray]:
        arms = self._arms(kinematics)  # (2, 4, 3) world-axis corner offsets r
        linear, angular = kinematics.jacobians()
        lever = arms[..., _YX] * _SIGN  # (2, 4, 2): (r_y, -r_x)
        jz = linear[self.rows, 2:3] + lever @ angular[self.rows, :2]  # (2, 4, nv)
        z = kinematics.pos[self.rows, 2:3] + arms[..., 2]  # (2, 4) [m]
        gap = z - frame.targets.clearance[frame.t][:, None]
        # above its least height a corner closes a share of the gap; below the floor it comes back
        # up at once; below a clearance but above the floor it comes up by a share of the gap
        h = np.where(z < 0, z, self.gain * gap)
        return -jz.reshape(-1, jz.shape[-1]), h.ravel()


_YX = np.array([1, 0])
_SIGN = np.array([1.0, -1.0])


__all__ = ["FloorLimit"]
