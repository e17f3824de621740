"""The robot's collision geometry as the IK's self-collision limit sees it.

From the robot's self-collision model (``harmon.robots.self_collision``: the URDF's collision
geometry, meshes as cached convex hulls, the pairs worth checking) on the IK's reduced model, where
the fingers are locked: every convex piece of a link group that no IK joint separates (a hand and
its fingers) becomes one convex hull, so a hand is one shape. A pair of shapes is checked when some
pair of their geometries is one the model checks (not adjacent, not in the spec's ignore list, not
touching at the neutral pose); ``can_meet`` then drops the pairs that no motion within the joint
limits brings within the detection distance.

The broad phase: each shape is held by one sphere fixed to its joint; two shapes go to coal only when
their spheres come within the detection distance. The spheres are placed from frames the IK's
kinematics pass already has (``placing_frames``: a frame on the shape's joint, the joint's own where
the IK has none), so the broad phase costs no extra forward kinematics.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from harmon.robots.self_collision import SelfCollisionModel

SAMPLES = 7  # values per joint when a pair's reach is sampled (pairs separated by at most REACH_JOINTS joints)
REACH_JOINTS = 3
TOUCH = 1e-6  # [m] closer than this the witness points coincide: coal's normal is used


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


def _enclosing(shape: Shape) -> tuple[np.ndarray, float]:
    """A sphere holding ``shape``: its centre (3,) [m] in the joint's frame and its radius [m]."""
    g, rot, pos = shape.geometry, shape.placement.rotation, shape.placement.translation
    if isinstance(g, (coal.Cylinder, coal.Capsule)):
        extra = float(g.radius) if isinstance(g, coal.Capsule) else 0.0
        return pos, float(np.hypot(float(g.radius), float(g.halfLength))) + extra
    if isinstance(g, coal.Sphere):
        return pos, float(g.radius)
    if isinstance(g, coal.Box):
        return pos, float(np.linalg.norm(np.asarray(g.halfSide, dtype=float)))
    pts = _points(g) @ rot.T + pos
    centre = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
    return centre, float(np.linalg.norm(pts - centre, axis=1).max())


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
        locked_pose: np.ndarray | None = None,
    ) -> None:
        """``collisions``: the robot's self-collision model; ``locked`` the joints of ``full`` the reduced
        model locks, held at ``locked_pose`` (nq of ``full``; the neutral pose by default); only pairs
        with a shape on one of ``parts`` are kept, and of those only the ones that can come within
        ``within`` [m]."""
        pose = pin.neutral(full) if locked_pose is None else locked_pose
        _, geom = pin.buildReducedModel(full, collisions.geom, locked, pose)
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
        self.unique_joints = sorted(set(self.joints))
        spheres = [_enclosing(shape) for shape in self.shapes]
        self.centres = np.array([c for c, _ in spheres])  # (S, 3) [m] in each shape's joint frame
        self.radii = np.array([r for _, r in spheres])  # (S,) [m]
        self.within = within  # [m] the broad phase hands a pair to coal when its spheres come this close
        self.reach2 = (self.radii[self.pairs[:, 0]] + self.radii[self.pairs[:, 1]] + within) ** 2  # (P,) [m^2]
        self.levers = self._levers(reduced)  # (P, nv) [m]
        self._pair_list = [(a, b) for a, b in self.pairs.tolist()]  # (P,) shape indices, as ints
        self._first, self._second = self.pairs[:, 0].copy(), self.pairs[:, 1].copy()  # (P,) each
        self._request, self._result = coal.DistanceRequest(), coal.DistanceResult()

    def _levers(self, model: pin.Model) -> np.ndarray:
        """(P, nv) [m] for each pair and each joint between its shapes, the farthest any point of the
        shapes lies from that joint (the joint offsets down to the shape plus the shape's sphere): how
        far a radian of the joint moves the point, whatever the others do; zero off the path."""
        extent = np.linalg.norm(self.centres, axis=1) + self.radii  # (S,) [m] from the shape's joint
        offset = [float(np.linalg.norm(model.jointPlacements[j].translation)) for j in range(model.njoints)]
        levers = np.zeros((len(self.pairs), model.nv))
        for p, (a, b) in enumerate(self.pairs.tolist()):
            ja, jb = self.joints[a], self.joints[b]
            for j in _path(model, ja, jb):
                shape = a if j in _chain(model, ja) else b
                reach, k = extent[shape], self.joints[shape]
                while k != j:  # joint offsets from j down to the shape's joint
                    reach += offset[k]
                    k = model.parents[k]
                joint = model.joints[j]
                levers[p, joint.idx_v : joint.idx_v + joint.nv] = reach
        return levers

    def near(self, centres: np.ndarray) -> np.ndarray:
        """(k,) the pairs whose spheres come within ``within`` of each other, the spheres' world centres
        being ``centres`` (S, 3) [m]."""
        between = centres[self._first] - centres[self._second]  # (P, 3)
        return np.nonzero(np.einsum("pi,pi->p", between, between) < self.reach2)[0]

    def distances(self, oMi: pin.StdVec_SE3, pairs: np.ndarray) -> tuple[np.ndarray, ...]:
        """Coal's distances (k,) [m] of ``pairs`` (k,) at the joint placements ``oMi``, the witness points
        on their first and second shapes (k, 3) [m] and unit normals from the first to the second (k, 3).

        The normal is the witness points' difference over the distance (the gradient of the distance),
        coal's own only where the shapes touch: near parallel cylinders coal's is off by degrees."""
        k = len(pairs)
        d, first, second, touch = np.empty(k), np.empty((k, 3)), np.empty((k, 3)), np.empty((k, 3))
        request, result, shapes = self._request, self._result, self.shapes
        placed: dict[int, pin.SE3] = {}  # shape index -> its world placement (a shape is in several pairs)
        for i, pair in enumerate(pairs.tolist()):
            sa, sb = self._pair_list[pair]
            a, b = shapes[sa], shapes[sb]
            if sa not in placed:
                placed[sa] = oMi[a.joint] * a.placement
            if sb not in placed:
                placed[sb] = oMi[b.joint] * b.placement
            result.clear()
            d[i] = coal.distance(a.geometry, placed[sa], b.geometry, placed[sb], request, result)
            first[i], second[i], touch[i] = result.getNearestPoint1(), result.getNearestPoint2(), result.normal
        apart = d > TOUCH
        normal = np.where(apart[:, None], (second - first) / np.where(apart, d, 1.0)[:, None], touch)
        return d, first, second, normal


def placing_frames(model: pin.Model, joints: list[int], frames: list[str]) -> list[str]:
    """For each of ``joints`` (reduced-model indices), a frame of ``model`` fixed to it: the first of
    ``frames`` on that joint, else the joint's own frame."""
    on: dict[int, str] = {}
    for name in frames:
        on.setdefault(model.frames[model.getFrameId(name)].parentJoint, name)
    return [on.get(j, model.names[j]) for j in joints]


__all__ = ["CollisionShapes", "Shape", "can_meet", "placing_frames"]
