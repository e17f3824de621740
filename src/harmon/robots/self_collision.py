"""The robot's self-collision model: its URDF collision geometry (Pinocchio + coal) and the link pairs
worth checking. Quality, execution and the retargeter's collision limit all ask this one model.

The URDF's primitives (cylinders, spheres) are used as they are; the collision meshes as their
convex hulls, cached on disk (``harmon.robots.collision_hulls``; MuJoCo collides meshes that way
too), which is slightly conservative and keeps GJK fast.

Pairs that are never checked:

- geometries on the same joint or on directly connected joints (adjacent links);
- two geometries of the same hand (fingers touch each other and the palm by design);
- link pairs the robot spec lists in ``collisions.ignore``;
- pairs already in contact at the standing pose (``retarget.stand_pose``, the zero pose unless the
  spec gives one: the URDF primitives overlap there, so contact says nothing about the motion).

For one configuration (Pinocchio ``q`` of the full model): :meth:`SelfCollisionModel.collide` says
which pairs penetrate and how deep, :meth:`~SelfCollisionModel.collides` whether any does, and
:meth:`~SelfCollisionModel.distances` gives the pairs closer than a margin with their signed
distance, witness points and normal (coal's ``computeDistance``), what a velocity-damper limit needs.
A cheap bounding-sphere test picks the pairs worth handing to coal.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from itertools import combinations

import coal
import numpy as np
import pinocchio as pin

from harmon.robots.collision_hulls import with_hulls
from harmon.robots.model import RobotModel

KEPT_MODELS = 4  # collision models kept per process (building one parses the meshes)


@dataclass(frozen=True)
class PairDistance:
    """How far apart the two geometries of a checked pair are at one configuration (world frame)."""

    pair: int  # index into ``SelfCollisionModel.pair_index``
    links: tuple[str, str]  # the geometries' URDF links
    joints: tuple[int, int]  # their parent joints in the full Pinocchio model (for Jacobians)
    distance: float  # [m] signed: negative when the geometries penetrate
    points: np.ndarray  # (2, 3) [m] witness points on the first and on the second geometry
    normal: np.ndarray  # (3,) unit vector from the first geometry towards the second


def body_part(robot: RobotModel, link: str) -> str:
    """Coarse body part of a link: left_hand, right_arm, torso, head, left_leg, pelvis, ...

    From the robot's kinematic tree and joint groups (``harmon.robots.parts``)."""
    return robot.parts.get(link, "pelvis")


def _convex(geom: pin.GeometryModel) -> None:
    """Collision meshes -> their convex hulls, in place: GJK instead of triangle-soup tests."""
    for g in geom.geometryObjects:
        if isinstance(g.geometry, coal.BVHModelBase):
            g.geometry.buildConvexHull(True, "Qt")
            g.geometry = g.geometry.convex


class SelfCollisionModel:
    """The collision geometry of one robot with its filtered pair list."""

    def __init__(self, robot: RobotModel) -> None:
        self.robot = robot
        # the prepared URDF (mesh paths absolute, package:// resolved), collision meshes as cached hulls
        self.geom = pin.buildGeomFromUrdfString(robot.model, with_hulls(robot.urdf_text), pin.COLLISION)
        _convex(self.geom)
        objs = self.geom.geometryObjects
        self.links = [robot.model.frames[g.parentFrame].name for g in objs]
        self.parts = [body_part(robot, link) for link in self.links]
        self.joints = np.array([g.parentJoint for g in objs], dtype=int)  # (G,) parent joint of each geometry
        self.radius = np.empty(len(objs))  # (G,) [m] bounding-sphere radius
        self.center = np.empty((len(objs), 3))  # (G, 3) [m] bounding-sphere centre in the geometry frame
        for i, g in enumerate(objs):
            g.geometry.computeLocalAABB()
            self.radius[i] = g.geometry.aabb_radius
            self.center[i] = g.geometry.aabb_center
        candidates, self.excluded = self._candidates()
        for a, b in candidates:
            self.geom.addCollisionPair(pin.CollisionPair(a, b))
        self.pair_index = np.array(candidates, dtype=int).reshape(-1, 2)  # (P, 2) geometry indices
        self.data = pin.GeometryData(self.geom)
        for req in self.data.collisionRequests:
            req.enable_contact = True
        standing = robot.to_q(np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0, 0.0]), robot.stand_joint_pos())
        touching = set(np.flatnonzero(self.collide(standing, range(len(candidates)))[0]))
        self.excluded["touching_at_neutral"] = len(touching)
        self.active = np.array([k for k in range(len(candidates)) if k not in touching], dtype=int)  # (A,)

    def _candidates(self) -> tuple[list[tuple[int, int]], dict[str, int]]:
        """Geometry pairs worth checking, and how many were left out for each reason."""
        parents = self.robot.model.parents
        excluded = {"adjacent": 0, "same_hand": 0, "ignored_by_spec": 0, "touching_at_neutral": 0}
        ignored = {frozenset(pair) for pair in self.robot.spec.collisions.ignore}
        candidates = []
        for a, b in combinations(range(len(self.links)), 2):
            ja, jb = int(self.joints[a]), int(self.joints[b])
            if ja == jb or parents[ja] == jb or parents[jb] == ja:
                excluded["adjacent"] += 1
            elif self.parts[a] == self.parts[b] and self.parts[a].endswith("_hand"):
                excluded["same_hand"] += 1
            elif frozenset((self.links[a], self.links[b])) in ignored:
                excluded["ignored_by_spec"] += 1
            else:
                candidates.append((a, b))
        return candidates, excluded

    def _place(self, q: np.ndarray) -> np.ndarray:
        """Geometry placements at ``q`` (nq,); (G, 3) [m] world centres of the bounding spheres."""
        pin.forwardKinematics(self.robot.model, self.robot.data, q)
        pin.updateGeometryPlacements(self.robot.model, self.robot.data, self.geom, self.data)
        return np.array([p.act(c) for p, c in zip(self.data.oMg, self.center, strict=True)])

    def _near(self, q: np.ndarray, pairs: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """``pairs`` whose bounding spheres come within ``margin`` [m] of each other at ``q``, closest first."""
        centers = self._place(q)
        ia, ib = self.pair_index[pairs, 0], self.pair_index[pairs, 1]
        overlap = self.radius[ia] + self.radius[ib] - np.linalg.norm(centers[ia] - centers[ib], axis=1)
        order = np.argsort(-overlap)
        return pairs[order[overlap[order] >= -margin]]

    def collides(self, q: np.ndarray, pairs: Iterable[int]) -> bool:
        """Whether any of ``pairs`` (indices into ``pair_index``) collides at ``q`` (stops at the first)."""
        near = self._near(q, np.fromiter(pairs, dtype=int))
        return any(pin.computeCollision(self.geom, self.data, int(k)) for k in near)

    def collide(self, q: np.ndarray, pairs: Iterable[int]) -> tuple[np.ndarray, np.ndarray]:
        """(P,) bool: which of ``pairs`` (indices into ``pair_index``) collide at ``q``; (P,) [m] how deep."""
        pairs = np.fromiter(pairs, dtype=int)
        hit, depth = np.zeros(len(self.pair_index), bool), np.zeros(len(self.pair_index))
        if len(pairs) == 0:
            return hit, depth
        for k in self._near(q, pairs):  # bounding spheres first
            if pin.computeCollision(self.geom, self.data, int(k)):
                hit[k] = True
                res = self.data.collisionResults[int(k)]
                depth[k] = max(
                    (abs(res.getContact(i).penetration_depth) for i in range(res.numContacts())), default=0.0
                )
        return hit, depth

    def distances(self, q: np.ndarray, within: float, pairs: Iterable[int] | None = None) -> list[PairDistance]:
        """The pairs (default: every active pair) closer than ``within`` [m] at ``q``, closest first."""
        chosen = self.active if pairs is None else np.fromiter(pairs, dtype=int)
        out = []
        for k in self._near(q, chosen, margin=within):
            res = pin.computeDistance(self.geom, self.data, int(k))
            if res.min_distance >= within:
                continue
            a, b = self.pair_index[k]
            out.append(
                PairDistance(
                    pair=int(k),
                    links=(self.links[a], self.links[b]),
                    joints=(int(self.joints[a]), int(self.joints[b])),
                    distance=float(res.min_distance),
                    points=np.array([res.getNearestPoint1(), res.getNearestPoint2()]),
                    normal=np.array(res.normal, dtype=float),
                )
            )
        return sorted(out, key=lambda d: d.distance)

    def pairs_between(self, parts: set[str]) -> np.ndarray:
        """Active pairs with exactly one geometry on a body part of ``parts`` (the other elsewhere)."""
        inside = [(self.parts[a] in parts) != (self.parts[b] in parts) for a, b in self.pair_index[self.active]]
        return self.active[np.array(inside, dtype=bool)] if len(self.active) else self.active


_MODELS: dict[str, SelfCollisionModel] = {}


def self_collision_model(robot: RobotModel) -> SelfCollisionModel:
    """The self-collision model of ``robot``, cached by the model's identity (building it parses the meshes)."""
    if robot.identity not in _MODELS:
        if len(_MODELS) >= KEPT_MODELS:
            _MODELS.pop(next(iter(_MODELS)))
        _MODELS[robot.identity] = SelfCollisionModel(robot)
    return _MODELS[robot.identity]


__all__ = ["PairDistance", "SelfCollisionModel", "body_part", "self_collision_model"]
