"""The self-collision limit: no two links closer than a safety distance (mink's collision avoidance).

For every pair of collision shapes (``CollisionShapes``) closer than ``detection`` [m], coal gives
their distance ``d`` and witness points ``p_a``, ``p_b``. The distance moves along a step with
``dd = n^T (J_b(p_b) - J_a(p_a)) dq``, ``n = (p_b - p_a) / d`` (the envelope theorem; coal's own
normal where the shapes touch), ``J(p)`` the world-aligned Jacobian of a point fixed to the shape.
The velocity damper ``dd >= -gain (d - d_safe)`` lets one step close a share ``gain`` of the gap
above ``d_safe``; a pair already inside ``d_safe`` may not come closer (its bound is zero, so a step
that stands still is always feasible, as with the other limits). The values are ``d_safe - d``.

Pairs of body parts the description brings together (``targets.touching``: a clap's hands, a hand
on the hips) are left out over their interval.

Each step asks the broad phase (one bounding sphere per shape) which pairs may be within the
detection distance. What coal said about such a pair is carried to the later steps and frames of
the solve (``FrameContext.scratch``): its distance moved along its row (``d - G dq``) and the row as
it was. The carried distance misses about ``(sum_j sqrt(r_j) |dq_j|)^2 / 2`` (``dq_j``: how far joint
``j`` between the two shapes has turned since; ``r_j``: the farthest point of the shapes from it; a
point carried by joints ``j`` and ``k`` moves to second order by at most the lever of the one nearer
the shape), so coal is asked again once that exceeds ``accuracy``, or the pair's distance
above the detection distance. A pair held near its safety distance is asked at most steps, one
far from touching keeps its row over several frames. The distance depends only on the joints
between the shapes, so the floating base never counts. The later steps of one chain of a frame
(``FrameContext`` the same) carry the near pairs of its first step while no body joint has moved
more than ``reuse`` since.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from harmon.retarget.collision_shapes import CollisionShapes, placing_frames
from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits.base import Limit

BASE = 6  # tangent coordinates of the floating base


# (3, 3, 3) the Levi-Civita symbol: einsum("ijk,pj,pk->pi", _EPS, a, b) is the row-wise a x b
_EPS = np.zeros((3, 3, 3))
for _i, _j, _k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _EPS[_i, _j, _k], _EPS[_i, _k, _j] = 1.0, -1.0


class _Known:
    """What one solve knows of every pair (P of them) from the last time coal was asked about it."""

    def __init__(self, pairs: int, nv: int) -> None:
        self.at = np.zeros((pairs, nv - BASE))  # body coordinates then
        self.rows = np.zeros((pairs, nv))  # (P, nv) G = -dd/d(dq) then
        # (P,) [m] the distance then plus G . at, so that the distance carried to ``body`` is
        # ``offset - G[:, 6:] @ body``
        self.offset = np.zeros(pairs)
        self.asked = np.zeros(pairs, dtype=bool)  # (P,) coal was asked about the pair in this solve


@dataclass(frozen=True)
class _Chain:
    """The near pairs at the first step of one chain of a frame, carried to its later steps."""

    frame: FrameContext  # the chain's (one per chain of a frame)
    body: np.ndarray  # (nv - 6,) body coordinates at its first step
    rows: np.ndarray  # (k, nv) G of the near pairs
    offset: np.ndarray  # (k,) [m] distance plus G . body, as in ``_Known``
    distance: np.ndarray  # (k,) [m] at the first step


class SelfCollisionLimit(Limit):
    """Pairs of the robot's links kept ``safe`` [m] apart; pairs closer than ``detection`` [m] enter the QP."""

    name = "self-collision"

    def __init__(
        self,
        shapes: CollisionShapes,
        kinematics: FrameKinematics,
        safe: float,
        detection: float,
        gain: float,
        accuracy: float,
        reuse: float,
    ) -> None:
        """``kinematics`` must place a frame on every shape's joint (``placing_frames``)."""
        self.shapes = shapes
        self.safe = safe  # [m]
        self.detection = detection  # [m]
        self.gain = gain
        self._root_levers = np.sqrt(shapes.levers[:, BASE:])  # (P, nv - 6) [m^0.5]
        self.accuracy = accuracy  # [m]
        self.reuse = reuse  # [rad] or [m]
        self.model = model = kinematics.model
        names = placing_frames(model, shapes.unique_joints, list(kinematics.frames))
        by_joint = dict(zip(shapes.unique_joints, names, strict=True))
        # each shape's sphere centre in a frame of the kinematics on its joint (homogeneous (S, 4))
        self._rows_of = np.array([kinematics.index(by_joint[j]) for j in shapes.joints])  # (S,)
        local = [
            model.frames[model.getFrameId(by_joint[j])].placement.actInv(c)
            for j, c in zip(shapes.joints, shapes.centres, strict=True)
        ]
        self._centres = np.hstack([np.array(local), np.ones((len(local), 1))])  # (S, 4) [m]
        self._support = shapes.support[shapes.pairs[:, 0]], shapes.support[shapes.pairs[:, 1]]  # (P, nv) each
        self._neutral = pin.neutral(model) if model.nq - 1 != model.nv else None  # a body joint with nq != nv

    def _body(self, q: np.ndarray) -> np.ndarray:
        """(nv - 6,) coordinates of the body joints: ``q`` past the base, or, where some joint has more
        coordinates than velocities (a continuous joint), its tangent displacement from neutral."""
        if self._neutral is None:
            return q[BASE + 1 :]
        return pin.difference(self.model, self._neutral, q)[BASE:]

    # ---- exact, at the current configuration ------------------------------------------------
    def contacts(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, ...]:
        """The pairs closer than ``detection`` [m]: indices (k,), distances (k,) [m], witness points on
        the first and second shape (k, 3) [m] and unit normals from the first towards the second (k, 3)."""
        oMi = kinematics.data.oMi
        near = self.shapes.near(self._sphere_centres(kinematics))
        d, pa, pb, n = self.shapes.distances(oMi, near)
        kept = d < self.detection
        return near[kept], d[kept], pa[kept], pb[kept], n[kept]

    def _sphere_centres(self, kinematics: FrameKinematics) -> np.ndarray:
        """(S, 3) [m] the world centres of the shapes' bounding spheres."""
        return np.einsum("sij,sj->si", kinematics.homogeneous[self._rows_of, :3], self._centres)

    def values(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        return self.safe - self.contacts(kinematics, frame)[1]

    def _allowed(self, pairs: np.ndarray, frame: FrameContext) -> np.ndarray:
        """(k,) the ``pairs`` (k,) not among those ``frame.targets.touching`` lets touch at its frame."""
        touching = [key for key, frames in frame.targets.touching.items() if frames[frame.t]]
        if not touching:
            return pairs
        return pairs[np.array([self.shapes.parts[k] not in touching for k in pairs.tolist()], dtype=bool)]

    def linearise(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
        """``G`` (k, nv) and the distances (k,) [m] of the pairs closer than ``detection``."""
        pairs, d, pa, pb, n = self.contacts(kinematics, frame)
        return self._rows(kinematics, pairs, pa, pb, n), d

    def _rows(
        self, kinematics: FrameKinematics, pairs: np.ndarray, pa: np.ndarray, pb: np.ndarray, n: np.ndarray
    ) -> np.ndarray:
        """(k, nv) ``G`` of ``pairs`` from their witness points and normals (k, 3): a point ``p`` fixed to
        a shape moves by ``J_v dq + (J_w dq) x p``, so ``n^T J(p) = [n ; p x n]^T J`` (``J`` (6, nv) the
        world-frame joint Jacobian at the world origin), masked to the joints that move the shape."""
        k = len(pairs)
        normals = np.vstack([n, n])  # (2k, 3)
        wrench = np.hstack([normals, np.einsum("ijk,pj,pk->pi", _EPS, np.vstack([pa, pb]), normals)])  # (2k, 6)
        moved = wrench @ kinematics.data.J  # (2k, nv)
        first, second = self._support
        return first[pairs] * moved[:k] - second[pairs] * moved[k:]

    # ---- the QP's rows, from what the solve knows ---------------------------------------------
    def compute_qp_inequalities(
        self, kinematics: FrameKinematics, frame: FrameContext
    ) -> tuple[np.ndarray, np.ndarray]:
        rows, d = self.known(kinematics, frame)
        entered = d < self.detection
        return rows[entered], self.gain * np.maximum(d[entered] - self.safe, 0.0)

    def known(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
        """``G`` (k, nv) and distances (k,) [m] of the pairs the broad phase finds near, as the solve
        knows them (coal's, or carried to within ``accuracy``), the pairs the description brings
        together left out; computed once per step, whoever asks first."""
        body = self._body(kinematics.q)  # (nv - 6,)
        chain = frame.scratch.get(self.name + " chain")
        if isinstance(chain, _Chain) and chain.frame is frame and np.abs(body - chain.body).max() <= self.reuse:
            return chain.rows, chain.offset - chain.rows[:, BASE:] @ body  # carried along the rows
        chain = frame.scratch[self.name + " chain"] = self._evaluate(kinematics, frame, body)
        return chain.rows, chain.distance

    def within(
        self, kinematics: FrameKinematics, frame: FrameContext, distance: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """``G`` (k, nv) and distances (k,) [m] of the pairs closer than ``distance`` [m] (at most the
        detection distance) as the solve knows them (``known``): what ``SeparationTask`` pulls apart."""
        rows, d = self.known(kinematics, frame)
        kept = d < distance
        return rows[kept], d[kept]

    def _evaluate(self, kinematics: FrameKinematics, frame: FrameContext, body: np.ndarray) -> _Chain:
        """The pairs the broad phase finds near, their rows and distances: carried from what the solve
        knows, coal asked again where the carried distance may be off by more than ``accuracy``."""
        near = self.shapes.near(self._sphere_centres(kinematics))
        near = self._allowed(near, frame)  # pairs the description brings together are free to touch
        known = frame.scratch.get(self.name)
        if not isinstance(known, _Known):
            known = frame.scratch[self.name] = _Known(len(self.shapes.pairs), kinematics.model.nv)
        rows = known.rows[near]  # (k, nv)
        d = known.offset[near] - rows[:, BASE:] @ body  # (k,) [m] carried along the rows
        # (k,) [m] what the carried distance may miss: 0.5 (sum_j sqrt(lever_j) |dq_j|)^2 since coal was asked
        error = 0.5 * np.square((np.abs(body - known.at[near]) * self._root_levers[near]).sum(axis=1))
        look = np.nonzero((error > np.maximum(self.accuracy, d - self.detection)) | ~known.asked[near])[0]
        if len(look):
            asked = near[look]
            d[look], pa, pb, n = self.shapes.distances(kinematics.data.oMi, asked)
            rows[look] = new = self._rows(kinematics, asked, pa, pb, n)
            known.rows[asked], known.at[asked], known.asked[asked] = new, body, True
            known.offset[asked] = d[look] + new[:, BASE:] @ body
        return _Chain(frame, body.copy(), rows, d + rows[:, BASE:] @ body, d)


__all__ = ["SelfCollisionLimit"]
