"""The standing pose a motion starts from: the arms hanging down, slightly away from the body.

A human motion starts from a person standing with the arms at the sides; the retargeter starts
from ``[retarget.stand_pose]`` and its posture task pulls towards it. The zero pose of a URDF is
often not that pose (the G1's forearms point forward, Qinglong holds its arms out), and with the
arms simply hanging down a hand may sit inside a thigh, which every motion then repeats.

So for each arm whose wrist is not already below its shoulder centre (within ``HANGING``), the
arm is solved down from the shoulder centre as the T pose is solved straight out
(``tpose.solve_arm_along``): first straight, then from there with the forearm ``ELBOW_BEND``
forward of the upper arm, the other joints kept near the straight arm's. A straight arm would
leave the plane the elbow bends in to chance (turning the upper arm about itself does not move a
straight arm), and the first frame of a motion could find it turned half round. Link pairs whose
collision shapes meet in that pose are reported; then the arm's abduction joint turns it away
from the body in steps of ``STEP`` until every pair of the arm with the rest of the body is at
least ``CLEARANCE`` apart (structural neighbours, the links of one hand and adjacent links aside,
as in ``contacts.py``). Distances are coal's, on the same collision shapes as the self-collision
check (meshes as their convex hulls).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from harmon.robots.infer.body import Body, Limb
from harmon.robots.infer.contacts import structural
from harmon.robots.infer.kinematics import Kinematics
from harmon.robots.infer.tpose import solve_arm_along

HANGING = np.radians(20.0)  # an arm whose wrist lies within this of straight below the shoulder hangs
CLEARANCE = 0.02  # [m] the standing pose keeps each arm this far from the rest of the body
STEP = 0.02  # [rad] of abduction per try
MAX_ABDUCTION = 0.6  # [rad] beyond this the arm is no longer at the side: the search stops
DOWN = np.array([0.0, 0.0, -1.0])
ELBOW_BEND = np.radians(20.0)  # the forearm points this far forward of the upper arm, as a person's at rest
FOREARM = np.array([np.sin(ELBOW_BEND), 0.0, -np.cos(ELBOW_BEND)])


@dataclass(frozen=True)
class PairGap:
    """Two links' collision shapes at one pose: negative ``distance`` [m] when they penetrate."""

    links: tuple[str, str]
    distance: float  # [m]


@dataclass(frozen=True)
class StandingPose:
    """The proposed standing pose and what it had to clear."""

    angles: dict[str, float]  # joint -> [rad]; joints left out stay at zero (empty: the zero pose)
    colliding: tuple[PairGap, ...]  # pairs meeting with the arms hanging down (not yet turned away), deepest first
    clearance: dict[str, PairGap]  # side -> the arm's closest pair in the proposed pose
    abduction: dict[str, float]  # side -> [rad] turned away from the body to reach ``CLEARANCE``


class BodyShapes:
    """The URDF's collision shapes on the Kinematics' model, with the pairs that can say something."""

    def __init__(self, kin: Kinematics, hands: set[str]) -> None:
        from harmon.robots.collision_hulls import with_hulls
        from harmon.robots.self_collision import _convex

        self.kin = kin
        self.geom = pin.buildGeomFromUrdfString(kin.model, with_hulls(kin.text), pin.COLLISION)
        _convex(self.geom)
        objs = self.geom.geometryObjects
        self.links = [kin.model.frames[g.parentFrame].name for g in objs]
        parents = kin.model.parents
        self.pairs: list[tuple[int, int]] = []
        for a in range(len(objs)):
            for b in range(a + 1, len(objs)):
                ja, jb = objs[a].parentJoint, objs[b].parentJoint
                la, lb = self.links[a], self.links[b]
                if ja == jb or parents[ja] == jb or parents[jb] == ja or (la in hands and lb in hands):
                    continue
                if not structural(kin, la, lb):
                    self.pairs.append((a, b))
        for a, b in self.pairs:
            self.geom.addCollisionPair(pin.CollisionPair(a, b))
        self.data = pin.GeometryData(self.geom)

    def gaps(self, angles: dict[str, float], moving: set[str] | None = None) -> list[PairGap]:
        """Every pair's gap at the pose ``angles`` (joint -> [rad]), closest first; with ``moving``
        (links) only pairs with one link in it and the other not."""
        model, data = self.kin.model, self.kin.model.createData()
        q = self.kin.configuration(angles)
        pin.updateGeometryPlacements(model, data, self.geom, self.data, q)
        out = []
        for k, (a, b) in enumerate(self.pairs):
            la, lb = self.links[a], self.links[b]
            if moving is not None and (la in moving) == (lb in moving):
                continue
            result = pin.computeDistance(self.geom, self.data, k)
            out.append(PairGap(tuple(sorted((la, lb))), float(result.min_distance)))
        return sorted(out, key=lambda g: g.distance)


def _hangs(kin: Kinematics, limb: Limb) -> bool:
    reach = kin.frame_pos(limb.wrist) - kin.frame_pos(limb.shoulder_center)
    return float(np.arccos(np.clip(-reach[2] / max(np.linalg.norm(reach), 1e-9), -1, 1))) < HANGING


def _hanging(kin: Kinematics, limb: Limb) -> dict[str, float]:
    """The arm hanging down from its shoulder centre, the elbow a little bent (the zero pose when it already hangs)."""
    if _hangs(kin, limb):
        return {}
    solved, _ = solve_arm_along(kin, limb, DOWN, [np.zeros(len(limb.arm))])
    straight = np.array([solved.get(j, 0.0) for j in limb.arm])
    starts = []
    for bend in (0.0, ELBOW_BEND, -ELBOW_BEND):  # from the straight arm; the elbow's sign is the URDF's
        start = straight.copy()
        start[limb.arm.index(limb.elbow)] += bend
        starts.append(start)
    angles, _ = solve_arm_along(kin, limb, DOWN, starts, FOREARM, around=straight)
    return angles


def _worst(gaps: list[PairGap]) -> dict[tuple[str, str], PairGap]:
    """The deepest gap of each link pair (a link may hold several shapes)."""
    out: dict[tuple[str, str], PairGap] = {}
    for gap in gaps:
        if gap.links not in out or gap.distance < out[gap.links].distance:
            out[gap.links] = gap
    return out


def propose_standing(kin: Kinematics, body: Body, abduction: dict[str, int], hands: set[str]) -> StandingPose:
    """The standing pose of the module docstring; ``abduction``: side -> the sign of the shoulder
    roll joint that swings that arm away from the body (``arms.*.abduction``)."""
    shapes = BodyShapes(kin, hands)
    down: dict[str, float] = {}
    for limb in body.sides.values():
        down |= _hanging(kin, limb)
    colliding = [g for g in _worst(shapes.gaps(down)).values() if g.distance <= 0.0]
    angles, clearance, turned = dict(down), {}, {}
    for side, limb in body.sides.items():
        roll = kin.tree.parent_joint[limb.shoulder_center]
        arm = kin.tree.subtree(kin.tree.joint_child[limb.arm[0]])
        low, high = kin.limits(roll)
        start, turn = down.get(roll, 0.0), 0.0
        value = start
        gap = shapes.gaps(angles, arm)[0]
        clear = CLEARANCE if not _hangs(kin, limb) or gap.distance <= 0.0 else 0.0  # a hanging arm clear of all stays
        while gap.distance < clear and turn + STEP <= MAX_ABDUCTION and low < value < high:
            turn += STEP
            value = float(np.clip(start + abduction[side] * turn, low, high))
            gap = shapes.gaps({**angles, roll: value}, arm)[0]
        angles[roll], clearance[side], turned[side] = round(value, 4), gap, round(turn, 4)
    kept = {j: v for j, v in angles.items() if abs(v) > 1e-3}
    return StandingPose(kept, tuple(sorted(colliding, key=lambda g: g.distance)), clearance, turned)
