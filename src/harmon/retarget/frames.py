"""Placements and Jacobians of the IK's frames, all frames in one pass (the IK's configuration).

Pinocchio's joint Jacobian in the world frame, ``data.J`` (6, nv), maps a tangent displacement to
the spatial displacement of each joint's body, expressed at the world origin: linear part
``v_O`` and angular part ``w``. A point ``p`` fixed to a body moves by ``v_O + w x p``, and a frame
attached to joint ``j`` only sees the columns of the joints that support ``j``. So one call of
``computeJointJacobians`` gives every frame's world-aligned Jacobian as masked rows of ``data.J``:

    J_lin(frame) = mask * (J[:3] - p x J[3:])        J_ang(frame) = mask * J[3:]
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

# (3, 9): p @ _SKEW, reshaped (3, 3), is the cross-product matrix of p: [p]_ik = eps_ijk p_j
_SKEW = np.zeros((3, 9))
for _i, _j, _k, _sign in ((0, 1, 2, 1), (0, 2, 1, -1), (1, 2, 0, 1), (1, 0, 2, -1), (2, 0, 1, 1), (2, 1, 0, -1)):
    _SKEW[_j, 3 * _i + _k] = _sign


class FrameKinematics:
    """One configuration of a model and the world placements and Jacobians of a fixed list of frames."""

    def __init__(self, model: pin.Model, frames: Sequence[str]) -> None:
        self.model = model
        self.data = model.createData()
        self.frames = tuple(frames)
        self.ids = [model.getFrameId(f) for f in self.frames]
        # the frames' world placements in ``data`` (live references: ``update`` refreshes them in place)
        self._placements = [self.data.oMf[i] for i in self.ids]
        self.support = np.zeros((len(self.ids), model.nv))  # (F, nv) 1 where a joint moves the frame
        for k, fid in enumerate(self.ids):
            joint = model.frames[fid].parentJoint
            while joint > 0:
                jm = model.joints[joint]
                self.support[k, jm.idx_v : jm.idx_v + jm.nv] = 1.0
                joint = model.parents[joint]
        self.support3 = self.support[:, None, :]  # (F, 1, nv)
        self.q = pin.neutral(model)
        self.pos = np.zeros((len(self.ids), 3))  # (F, 3) [m] world positions
        self.rot = np.tile(np.eye(3), (len(self.ids), 1, 1))  # (F, 3, 3) world rotations
        self.homogeneous = np.tile(np.eye(4), (len(self.ids), 1, 1))  # (F, 4, 4) world placements
        self._jacobians: tuple[np.ndarray, np.ndarray] | None = None

    def index(self, frame: str) -> int:
        return self.frames.index(frame)

    def update(self, q: np.ndarray) -> None:
        """Forward kinematics and joint Jacobians at ``q`` (nq,)."""
        self.q = q.astype(float, copy=True)
        pin.computeJointJacobians(self.model, self.data, self.q)
        pin.updateFramePlacements(self.model, self.data)
        self.homogeneous = h = np.array([placement.homogeneous for placement in self._placements])  # (F, 4, 4)
        self.pos = h[:, :3, 3]
        self.rot = h[:, :3, :3]
        self._jacobians = None

    def jacobians(self) -> tuple[np.ndarray, np.ndarray]:
        """Linear (F, 3, nv) and angular (F, 3, nv) world-aligned Jacobians of every frame."""
        if self._jacobians is None:
            jac = self.data.J
            w = jac[3:]  # (3, nv)
            skew = (self.pos @ _SKEW).reshape(-1, 3, 3)  # (F, 3, 3): skew @ w = p x w
            self._jacobians = (self.support3 * (jac[:3] - skew @ w), self.support3 * w)
        return self._jacobians

    def integrate(self, dq: np.ndarray) -> np.ndarray:
        """(nq,) the configuration displaced by ``dq`` (nv,) in the tangent space."""
        return pin.integrate(self.model, self.q, dq)


__all__ = ["FrameKinematics"]
