"""The wrench a motion needs from outside, and how much of it the feet can supply.

Inverse dynamics of the free-floating model (Pinocchio's RNEA on q, v, a) gives, in its first six
components, the wrench the world must apply to the floating base for the motion to happen: the
rate of change of the whole body's momentum minus gravity. It is moved to the world frame and
taken about the centre of mass, ``w = (f, tau_G)`` [N, N m].

The feet can only push: every loaded sole corner ``p`` applies a force in the friction cone of the
floor (coefficient ``FRICTION``), linearised as the pyramid of its four edges
``(+-mu, 0, 1)``, ``(0, +-mu, 1)``, each scaled by a multiplier >= 0. The multipliers that bring
the contact wrench closest to ``w`` solve a non-negative least-squares problem. Forces and torques
are compared through ``length``: a torque ``tau`` counts as the force ``tau / length`` (with the
standing height of the centre of mass, the horizontal push at the CoM that would make it up), so
the residual is one force [N].
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from scipy.optimize import nnls

FRICTION = 0.7  # [-] floor friction coefficient of the linearised cones
GRAVITY = 9.81  # [m/s^2]

_EDGES = np.array([[FRICTION, 0.0, 1.0], [-FRICTION, 0.0, 1.0], [0.0, FRICTION, 1.0], [0.0, -FRICTION, 1.0]])
_EDGES /= np.linalg.norm(_EDGES, axis=1, keepdims=True)  # (4, 3) unit edges of the pyramid


def required_wrenches(model: pin.Model, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(T, 6) world wrenches ``(f, tau_G)`` [N, N m] about the CoM the motion needs from outside, and
    (T, 3) [m] the centres of mass, for configurations (T, nq), velocities and accelerations (T, nv)."""
    data = model.createData()
    wrench = np.empty((len(q), 6))
    com = np.empty((len(q), 3))
    for t in range(len(q)):
        tau = pin.rnea(model, data, q[t], v[t], a[t])
        base = pin.XYZQUATToSE3(q[t, :7])  # the floating base's placement, the frame of tau[:6]
        world = base.act(pin.Force(tau[:6]))  # about the world origin
        com[t] = pin.centerOfMass(model, data, q[t], False)
        wrench[t] = world.vector
    wrench[:, 3:] -= np.cross(com, wrench[:, :3])  # about the CoM
    return wrench, com


def contact_basis(points: np.ndarray, com: np.ndarray) -> np.ndarray:
    """(6, 4 N) wrenches about ``com`` (3,) of unit forces along the pyramid edges at ``points`` (N, 3)."""
    forces = np.tile(_EDGES, (len(points), 1))  # (4 N, 3)
    arms = np.repeat(points - com, len(_EDGES), axis=0)  # (4 N, 3)
    return np.vstack([forces.T, np.cross(arms, forces).T])


def residual(wrench: np.ndarray, points: np.ndarray, com: np.ndarray, length: float) -> np.ndarray:
    """(6,) the part of ``wrench`` (6,) about ``com`` that forces in the friction cones at ``points``
    (N, 3) cannot supply, when torques are weighed as forces at ``length`` [m]."""
    if len(points) == 0:
        return wrench.copy()
    scale = np.r_[np.ones(3), np.full(3, 1.0 / length)]
    basis = contact_basis(points, com)
    weights, _ = nnls(basis * scale[:, None], wrench * scale)
    return wrench - basis @ weights


def residual_force(residual: np.ndarray, length: float) -> np.ndarray:
    """(T,) [N] one force for residual wrenches (T, 6): ``sqrt(|f|^2 + |tau / length|^2)``."""
    return np.sqrt(np.sum(residual[..., :3] ** 2, axis=-1) + np.sum(residual[..., 3:] ** 2, axis=-1) / length**2)


def zmp(wrench: np.ndarray, com: np.ndarray) -> np.ndarray:
    """(T, 2) [m] the point of the floor (z = 0) about which the wrenches (T, 6) about ``com`` (T, 3)
    have no horizontal moment; NaN where they do not push up on the body."""
    f, tau = wrench[:, :3], wrench[:, 3:] + np.cross(com, wrench[:, :3])  # moment about the origin
    out = np.full((len(wrench), 2), np.nan)
    up = f[:, 2] > 1e-6
    out[up, 0] = -tau[up, 1] / f[up, 2]
    out[up, 1] = tau[up, 0] / f[up, 2]
    return out


__all__ = ["FRICTION", "GRAVITY", "contact_basis", "required_wrenches", "residual", "residual_force", "zmp"]
