"""The self-collision limit: no two links closer than a safety distance (mink's collision avoidance).

For every pair of collision shapes (``CollisionShapes``) closer than ``detection`` [m], coal gives
their distance ``d`` and witness points ``p_a``, ``p_b``. The distance moves along a step with
``dd = n^T (J_b(p_b) - J_a(p_a)) dq``, ``n = (p_b - p_a) / d`` (the envelope theorem; coal's own
normal where the shapes touch), ``J(p)`` the world-aligned Jacobian of a point fixed to the shape.
The velocity damper ``dd >= -gain (d - d_safe)`` lets one step close a share ``gain`` of the gap
above ``d_safe``; a pair already inside ``d_safe`` may not come closer (its bound is zero, so a step
that stands still is always feasible, as with the other limits). The values are ``d_safe - d``.

Pairs of body parts the description brings together (``targets.touching``: a clap's hands, a hand
on the hips) are left out over their interval. The later steps of a frame reuse the rows of its first step (kept in ``FrameContext.scratch``), with
the distances moved along them, while no coordinate has moved more than ``reuse`` since.
"""

from __future__ import annotations

from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from harmon.retarget.collision_shapes import CollisionShapes
from harmon.retarget.context import FrameContext
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.limits.base import Limit

TOUCH = 1e-6  # [m] closer than this the witness points coincide: coal's normal is used


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross products of (N, 3) arrays."""
    return np.stack(
        [
            a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0],
        ],
        axis=1,
    )


@dataclass(frozen=True)
class _Linearisation:
    t: int  # frame
    q: np.ndarray  # (nq,) where it was computed
    rows: np.ndarray  # (k, nv) G = -dd/d(dq)
    distances: np.ndarray  # (k,) [m]


class SelfCollisionLimit(Limit):
    """Pairs of the robot's links kept ``safe`` [m] apart; pairs closer than ``detection`` [m] enter the QP."""

    name = "self-collision"

    def __init__(self, shapes: CollisionShapes, safe: float, detection: float, gain: float, reuse: float) -> None:
        self.shapes = shapes
        self.safe = safe  # [m]
        self.detection = detection  # [m]
        self.gain = gain
        self.reuse = reuse  # [rad] or [m]
        self.request = coal.DistanceRequest()
        self.result = coal.DistanceResult()
        self._pairs = shapes.pairs.tolist()
        self._joint_rows = [shapes.unique_joints.index(j) for j in shapes.joints]

    def _candidates(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """Pairs that may be closer than ``detection``: near in the broad phase, and not known to be
        farther from an earlier distance of this solve and how far their joints moved since."""
        sh, oMi, q = self.shapes, kinematics.data.oMi, kinematics.q
        near = sh.near(np.array([oMi[j].homogeneous for j in sh.unique_joints]))
        touching = {key for key, frames in frame.targets.touching.items() if frames[frame.t]}
        if touching:  # pairs the description brings together are free to touch
            near = np.array([k for k in near.tolist() if sh.parts[k] not in touching], dtype=int)
        known = frame.scratch.get(self.name + " distances")
        if not isinstance(known, tuple) or not len(near):
            return near
        last_q, last_d = known
        bound = np.einsum("kj,kj->k", np.abs(q - last_q[near]), sh.levers[near])  # [m] how much closer they may be
        return near[last_d[near] - bound < self.detection]

    def contacts(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, ...]:
        """The pairs closer than ``detection``: indices (k,), distances (k,) [m], witness points on the
        first and second shape (k, 3) [m] and unit normals from the first towards the second (k, 3)."""
        sh, oMi, q = self.shapes, kinematics.data.oMi, kinematics.q
        known = frame.scratch.setdefault(
            self.name + " distances", (np.zeros((len(sh.pairs), len(q))), np.full(len(sh.pairs), -np.inf))
        )
        out: list[tuple[int, float, np.ndarray, np.ndarray, np.ndarray]] = []
        for k in self._candidates(kinematics, frame).tolist():
            a, b = self._pairs[k]
            first, second = sh.shapes[a], sh.shapes[b]
            self.result.clear()
            d = coal.distance(
                first.geometry,
                oMi[first.joint] * first.placement,
                second.geometry,
                oMi[second.joint] * second.placement,
                self.request,
                self.result,
            )
            known[0][k], known[1][k] = q, d
            if d >= self.detection:
                continue
            pa, pb = np.array(self.result.getNearestPoint1()), np.array(self.result.getNearestPoint2())
            normal = (pb - pa) / d if d > TOUCH else np.array(self.result.normal)
            out.append((k, d, pa, pb, normal))
        if not out:
            empty = np.zeros((0, 3))
            return np.zeros(0, dtype=int), np.zeros(0), empty, empty, empty
        return tuple(np.array([c[i] for c in out]) for i in range(5))

    def values(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        return self.safe - self.contacts(kinematics, frame)[1]

    def compute_qp_inequalities(
        self, kinematics: FrameKinematics, frame: FrameContext
    ) -> tuple[np.ndarray, np.ndarray]:
        kept = frame.scratch.get(self.name)
        if isinstance(kept, _Linearisation) and kept.t == frame.t:
            moved = pin.difference(kinematics.model, kept.q, kinematics.q)
            if np.max(np.abs(moved)) <= self.reuse:
                d = kept.distances - kept.rows @ moved
                return kept.rows, self.gain * np.maximum(d - self.safe, 0.0)
        rows, d = self.linearise(kinematics, frame)
        frame.scratch[self.name] = _Linearisation(frame.t, kinematics.q.copy(), rows, d)
        return rows, self.gain * np.maximum(d - self.safe, 0.0)

    def linearise(self, kinematics: FrameKinematics, frame: FrameContext) -> tuple[np.ndarray, np.ndarray]:
        """``G`` (k, nv) and the distances (k,) [m] of the pairs closer than ``detection``."""
        pairs, d, pa, pb, n = self.contacts(kinematics, frame)
        jac = kinematics.data.J  # (6, nv) world-frame joint Jacobian at the world origin
        linear = n @ jac[:3]  # (k, nv)
        first, second = self.shapes.pairs[pairs, 0], self.shapes.pairs[pairs, 1]
        support = self.shapes.support
        rows = support[first] * (linear - _cross(n, pa) @ jac[3:]) - support[second] * (
            linear - _cross(n, pb) @ jac[3:]
        )
        return rows, d


__all__ = ["SelfCollisionLimit"]
