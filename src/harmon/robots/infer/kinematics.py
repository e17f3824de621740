"""A URDF at its zero pose, for inferring a spec: link and joint placements, joint axes, limits.

The model is loaded from the prepared URDF (``robots/urdf.py``) with a free-flyer root at the
world origin; every quantity is in the world frame at zero joint angles unless a configuration is
given.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import pinocchio as pin

from harmon.robots.parts import KinematicTree
from harmon.robots.urdf import mimic_rules, prepared_urdf


@dataclass
class Kinematics:
    """Placements at the zero pose and the joint data of one URDF."""

    urdf: Path
    text: str  # the prepared URDF
    model: pin.Model
    tree: KinematicTree

    @classmethod
    def load(cls, urdf: Path, packages: tuple[Path, ...] = ()) -> Kinematics:
        text = prepared_urdf(urdf, packages)
        model = pin.buildModelFromXML(text, pin.JointModelFreeFlyer())
        return cls(urdf, text, model, KinematicTree.of(text))

    @cached_property
    def joints(self) -> tuple[str, ...]:
        """Movable joints in Pinocchio's order."""
        return tuple(self.model.names[i] for i in range(2, self.model.njoints))

    @cached_property
    def mimic(self) -> dict[str, str]:
        """Mimic joint -> the joint it follows."""
        return {r.joint: r.source for r in mimic_rules(self.text)}

    def _idx(self, joint: str) -> tuple[int, int]:
        j = self.model.getJointId(joint)
        return self.model.joints[j].idx_q, self.model.joints[j].idx_v

    def limits(self, joint: str) -> tuple[float, float]:
        """[rad] lower and upper position limit."""
        iq, _ = self._idx(joint)
        return float(self.model.lowerPositionLimit[iq]), float(self.model.upperPositionLimit[iq])

    def effort(self, joint: str) -> float:
        """[N m] URDF effort limit (0 when absent)."""
        value = float(self.model.effortLimit[self._idx(joint)[1]])
        return value if np.isfinite(value) and value < 1e30 else 0.0

    def configuration(self, angles: dict[str, float] | None = None) -> np.ndarray:
        """(nq,) the root at the origin, joints at zero except ``angles``."""
        q = pin.neutral(self.model)
        for joint, value in (angles or {}).items():
            q[self._idx(joint)[0]] = value
        return q

    def placements(self, q: np.ndarray | None = None, jacobians: bool = False) -> pin.Data:
        """Frame placements (and with ``jacobians`` the joint Jacobians) at ``q`` (default zero)."""
        data = self.model.createData()
        q = self.configuration() if q is None else q
        pin.framesForwardKinematics(self.model, data, q)
        if jacobians:
            pin.computeJointJacobians(self.model, data, q)
        return data

    @cached_property
    def zero(self) -> pin.Data:
        return self.placements(jacobians=True)

    def frame_pos(self, frame: str, data: pin.Data | None = None) -> np.ndarray:
        """(3,) [m] world position of a link or joint frame."""
        data = data or self.zero
        return data.oMf[self.model.getFrameId(frame)].translation.copy()

    def frame_rot(self, frame: str, data: pin.Data | None = None) -> np.ndarray:
        data = data or self.zero
        return data.oMf[self.model.getFrameId(frame)].rotation.copy()

    def joint_pos(self, joint: str) -> np.ndarray:
        """(3,) [m] world position of a movable joint's axis point at the zero pose."""
        return self.zero.oMi[self.model.getJointId(joint)].translation.copy()

    def joint_axis(self, joint: str, data: pin.Data | None = None) -> np.ndarray:
        """(3,) unit world axis of a revolute joint (its motion subspace's angular part); ``data``
        from :meth:`placements` with ``jacobians``."""
        data = data or self.zero
        j = self.model.getJointId(joint)
        jac = pin.getJointJacobian(self.model, data, j, pin.LOCAL_WORLD_ALIGNED)
        axis = jac[3:, self.model.joints[j].idx_v]
        return axis / max(float(np.linalg.norm(axis)), 1e-12)

    def inertia(self, joint: str, q: np.ndarray) -> float:
        """[kg m^2] the joint's own inertia at ``q`` (diagonal of the joint-space mass matrix)."""
        data = self.model.createData()
        mass = pin.crba(self.model, data, q)
        v = self._idx(joint)[1]
        return float(mass[v, v])
