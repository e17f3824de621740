"""The robot's collision geometry as the IK's self-collision limit sees it.

From the robot's self-collision model (``harmon.robots.self_collision``: the URDF's collision
geometry, meshes as cached convex hulls, the pairs worth checking) on the IK's reduced model, where
the fingers are locked: every convex piece of a link group that no IK joint separates (a hand and
its fingers) becomes one convex hull, so a hand is one shape. A pair of shapes is checked when some
pair of their geometries is one the model checks (not adjacent, not in the spec's ignore list, not
touching at the neutral pose); ``can_meet`` then drops the pairs that no motion within the joint
limits brings within the detection distance.

The broad phase: each shape is covered by a few spheres fixed to its joint (along a cylinder's axis,
clustered over a hull's vertices); two shapes go to coal only when two of their spheres come within
the detection distance.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from harmon.robots.self_collision import SelfCollisionModel

MOST_SPHERES = 4  # spheres covering one shape
SAMPLES = 7  # values per joint when a pair's reach is sampled (pairs separated by at most REACH_JOINTS joints)
REACH_JOINTS = 3


@dataclass(frozen=True)
class Shape:
    """One collision shape on the reduced model."""

    joint: int  # parent joint in the reduced model
    geometry: coal.CollisionGeometry
    placement: pin.SE3  # in the joint's frame
    link: str  # the URDF link (the first one, for a merged hand)
    part: str  # body part (left_hand, torso, ...)


def _points(geometry: coal.ConvexBase) -> np.ndarray:
    """(N, 3) [m] the vertices of a convex geometry, in its own frame."""
    return np.array(geometry.points(), dtype=float).reshape(-1, 3)


def _hull(points: np.ndarray) -> coal.ConvexBase:
    vec = coal.StdVec_Vec3s()
    for p in points:
        vec.append(np.asarray(p, dtype=float))
    return coal.Convex.convexHull(vec, False, "Qt")


def _shapes(geom: pin.GeometryModel, links: list[str], parts: list[str]) -> tuple[list[Shape], list[list[int]]]:
    """Shapes, and the geometry objects each one stands for: convex pieces on one joint merged."""
    objs = geom.geometryObjects
    shapes: list[Shape] = []
    members: list[list[int]] = []
    convex: dict[int, list[int]] = {}
    for i, g in enumerate(objs):
        if isinstance(g.geometry, coal.ConvexBase):
            convex.setdefault(g.parentJoint, []).append(i)
        else:
            shapes.append(Shape(g.parentJoint, g.geometry, g.placement, links[i], parts[i]))
            members.append([i])
    for joint, idx in convex.items():
        pts = np.vstack(
            [_points(objs[i].geometry) @ objs[i].placement.rotation.T + objs[i].placement.translation for i in idx]
        )
        shapes.append(Shape(joint, _hull(pts), pin.SE3.Identity(), links[idx[0]], parts[idx[0]]))
        members.append(idx)
    return shapes, members


def _cover(shape: Shape) -> tuple[np.ndarray, np.ndarray]:
    """Centres (k, 3) [m] in the joint frame and radii (k,) [m] of spheres holding ``shape``."""
    g, rot, pos = shape.geometry, shape.placement.rotation, shape.placement.translation
    if isinstance(g, (coal.Cylinder, coal.Capsule)):
        half, radius = float(g.halfLength), float(g.radius)
        k = min(MOST_SPHERES, max(1, int(np.ceil(2.0 * half / max(radius, 1e-3)))))
        along = (2.0 * (np.arange(k) + 0.5) / k - 1.0) * half
        return pos + along[:, None] * rot[:, 2], np.full(k, np.hypot(radius, half / k))
    if isinstance(g, coal.Sphere):
        return pos[None], np.array([float(g.radius)])
    if isinstance(g, coal.Box):
        sides = np.asarray(g.halfSide, dtype=float)
        local = np.array(list(itertools.product(*[(-h, h) for h in sides])))
    else:
        local = _points(g)
    pts = local @ rot.T + pos
    return _clusters(pts, MOST_SPHERES)


def _clusters(pts: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """k-means of ``pts`` (N, 3) seeded along their principal axis: centres and covering radii."""
    centre = pts.mean(axis=0)
    axis = np.linalg.svd(pts - centre, full_matrices=False)[2][0]
    s = (pts - centre) @ axis
    centres = centre + np.linspace(s.min(), s.max(), k + 2)[1:-1, None] * axis
    for _ in range(20):
        label = np.argmin(((pts[:, None] - centres[None]) ** 2).sum(-1), axis=1)
        centres = np.array([pts[label == j].mean(axis=0) if (label == j).any() else centres[j] for j in range(k)])
    label = np.argmin(((pts[:, None] - centres[None]) ** 2).sum(-1), axis=1)
    used = [j for j in range(k) if (label == j).any()]
    radii = np.array([np.linalg.norm(pts[label == j] - centres[j], axis=1).max() for j in used])
    return centres[used], radii


def _chain(model: pin.Model, j: int) -> list[int]:
    """Joint ``j`` and its ancestors, the floating base (joint 1) and the universe left out."""
    out = []
    while j > 1:
        out.append(j)
        j = model.parents[j]
    return out


def _path(model: pin.Model, a: int, b: int) -> list[int]:
    """Joints on the kinematic path between joints ``a`` and ``b`` (the floating base left out)."""
    ca, cb = _chain(model, a), _chain(model, b)
    return [j for j in ca + cb if (j in ca) != (j in cb)]


def can_meet(model: pin.Model, first: Shape, second: Shape, within: float) -> bool:
    """Whether the two shapes can come within ``within`` [m] inside the joint limits: sampled on a
    grid when at most ``REACH_JOINTS`` joints separate them, assumed when more do."""
    joints = _path(model, first.joint, second.joint)
    if len(joints) > REACH_JOINTS or any(model.joints[j].nq != 1 for j in joints):
        return True
    data = model.createData()
    request, result = coal.DistanceRequest(), coal.DistanceResult()
    index = [model.joints[j].idx_q for j in joints]
    grids = [np.linspace(model.lowerPositionLimit[i], model.upperPositionLimit[i], SAMPLES) for i in index]
    q = pin.neutral(model)
    for values in itertools.product(*grids):
        q[index] = values
        pin.forwardKinematics(model, data, q)
        result.clear()
        placed = [data.oMi[s.joint] * s.placement for s in (first, second)]
        if coal.distance(first.geometry, placed[0], second.geometry, placed[1], request, result) < within:
            return True
    return False


class CollisionShapes:
    """The shapes of a robot on the IK's reduced model, the pairs to check and their broad phase."""

    def __init__(
        self,
        collisions: SelfCollisionModel,
        full: pin.Model,
        locked: list[int],
        reduced: pin.Model,
        within: float,
        parts: tuple[str, ...],
    ) -> None:
        """``collisions``: the robot's self-collision model; ``locked`` the joints of ``full`` the reduced
        model locks; only pairs with a shape on one of ``parts`` are kept, and of those only the ones that
        can come within ``within`` [m]."""
        _, geom = pin.buildReducedModel(full, collisions.geom, locked, pin.neutral(full))
        self.shapes, members = _shapes(geom, collisions.links, collisions.parts)
        checked = {tuple(sorted(p)) for p in collisions.pair_index[collisions.active].tolist()}
        pairs = []
        for a, b in itertools.combinations(range(len(self.shapes)), 2):
            checked_pair = any(tuple(sorted((i, j))) in checked for i in members[a] for j in members[b])
            on_parts = self.shapes[a].part in parts or self.shapes[b].part in parts
            if checked_pair and on_parts and can_meet(reduced, self.shapes[a], self.shapes[b], within):
                pairs.append((a, b))
        self.pairs = np.array(pairs, dtype=int).reshape(-1, 2)  # (P, 2) shape indices
        self.parts = tuple("/".join(sorted((self.shapes[a].part, self.shapes[b].part))) for a, b in pairs)
        self.joints = [s.joint for s in self.shapes]
        self.support = np.zeros((len(self.shapes), reduced.nv))  # (S, nv) 1 where a joint moves the shape
        for k, joint in enumerate(self.joints):
            while joint > 0:
                jm = reduced.joints[joint]
                self.support[k, jm.idx_v : jm.idx_v + jm.nv] = 1.0
                joint = reduced.parents[joint]
        self._broad_phase(within)
        self.levers = self._levers(reduced)

    def _broad_phase(self, within: float) -> None:
        covers = [_cover(s) for s in self.shapes]
        owner = np.concatenate([np.full(len(c[1]), k) for k, c in enumerate(covers)])
        self.centres = np.vstack([c[0] for c in covers])  # (C, 3) [m] in their joint's frame
        self.radii = radii = np.concatenate([c[1] for c in covers])  # (C,) [m]
        self.sphere_owner = owner
        self.unique_joints = sorted(set(self.joints))
        self.sphere_joint = np.array([self.unique_joints.index(self.joints[o]) for o in owner])
        ia: list[int] = []
        ib: list[int] = []
        start: list[int] = []
        for a, b in self.pairs.tolist():
            start.append(len(ia))
            ca, cb = np.flatnonzero(owner == a), np.flatnonzero(owner == b)
            ia += np.repeat(ca, len(cb)).tolist()
            ib += np.tile(cb, len(ca)).tolist()
        self._ia, self._ib = np.array(ia, dtype=int), np.array(ib, dtype=int)
        self.flat = self._ia * len(self.centres) + self._ib  # into the (C, C) matrix of centre products
        count = len(self.centres)
        self._centres_h = np.vstack([self.centres.T, np.ones(count)])  # (4, C)
        rows = 3 * self.sphere_joint[:, None] + np.arange(3)  # (C, 3) rows of each centre's joint
        self._own = (rows * count + np.arange(count)[:, None]).ravel()  # into the (3 J, C) product
        self.start = np.array(start, dtype=int)
        self.reach2 = (radii[ia] + radii[ib] + within) ** 2  # [m^2]

    def _levers(self, model: pin.Model) -> np.ndarray:
        """(P, nq) [m] per radian (or metre) of each joint between a pair's two shapes: how far the
        joint can move the pair's points relative to each other, whatever the other joints do (the
        joint offsets down to the shape plus the shape's extent); zero off the path between them."""
        extent = np.zeros(len(self.shapes))
        for k in range(len(self.shapes)):
            own = np.flatnonzero(self.sphere_owner == k)
            extent[k] = np.max(np.linalg.norm(self.centres[own], axis=1) + self.radii[own])
        offset = [float(np.linalg.norm(model.jointPlacements[j].translation)) for j in range(model.njoints)]
        levers = np.zeros((len(self.pairs), model.nq))
        for p, (a, b) in enumerate(self.pairs.tolist()):
            ja, jb = self.joints[a], self.joints[b]
            for j in _path(model, ja, jb):
                shape = a if j in _chain(model, ja) else b
                reach, k = extent[shape], self.joints[shape]
                while k != j:  # joint offsets from j down to the shape's joint
                    reach += offset[k]
                    k = model.parents[k]
                levers[p, model.joints[j].idx_q] = reach
        return levers

    def near(self, placements: np.ndarray) -> np.ndarray:
        """Pairs whose spheres come within the detection distance, with the joints' world placements
        ``placements`` (J, 4, 4) in ``unique_joints`` order."""
        if not len(self.pairs):
            return np.zeros(0, dtype=int)
        # every joint's transform applied to every centre in one product, then each centre's own joint
        world = (placements[:, :3, :].reshape(-1, 4) @ self._centres_h).ravel()[self._own].reshape(-1, 3)  # (C, 3)
        sq = np.einsum("ij,ij->i", world, world)
        gap2 = sq[self._ia] + sq[self._ib] - 2.0 * (world @ world.T).ravel()[self.flat]
        return np.flatnonzero(np.minimum.reduceat(gap2 - self.reach2, self.start) < 0.0)


__all__ = ["CollisionShapes", "Shape", "can_meet"]
