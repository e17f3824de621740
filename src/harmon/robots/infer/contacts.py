"""Link pairs whose collision shapes already touch at the zero pose, and which of them to ignore.

A pair of structural neighbours (a head shell resting on the chest plate, overlapping forearm
links, a shoulder housing against the torso: one link hangs from the other through at most
``STRUCTURAL_JOINTS`` movable joints) says nothing about a motion: it goes into the spec's
``collisions.ignore``, so the self-collision check skips it and the simulation excludes it, where
MuJoCo would otherwise push the links apart for the whole run. Any other touching pair (a hand in
the thigh, a forearm in the belly) is a problem of the pose, exactly what a motion will hit: it is
never ignored (``standing.py`` proposes a standing pose that clears it). Pairs inside one hand are
excluded by the hand anyway and are not listed; parent and child links never collide in MuJoCo.
"""

from __future__ import annotations

from harmon.robots.infer.kinematics import Kinematics

LIFT = 5.0  # [m] the robot is hung this high so that nothing touches the floor
STRUCTURAL_JOINTS = 3  # a link this many movable joints or fewer below another is its structural neighbour


def joints_between(kin: Kinematics, upper: str, lower: str) -> int | None:
    """Movable joints from link ``upper`` down to link ``lower``; None if ``lower`` is not below it."""
    tree = kin.tree
    if upper not in tree.path_links(lower):
        return None
    return sum(1 for j in tree.ancestors(lower) if tree.movable(j) and upper in tree.path_links(tree.joint_parent[j]))


def structural(kin: Kinematics, a: str, b: str) -> bool:
    """Whether links ``a`` and ``b`` touch because they are built next to each other (see the module)."""
    counts = [n for n in (joints_between(kin, a, b), joints_between(kin, b, a)) if n is not None]
    return bool(counts) and min(counts) <= STRUCTURAL_JOINTS


def touching_pairs(kin: Kinematics, hands: set[str]) -> list[list[str]]:
    """Sorted link pairs in contact at the zero pose, leaving out pairs within ``hands`` (links)."""
    import mujoco

    from harmon.robots.mujoco_model import ensure_offscreen_gl, urdf_for_mujoco

    ensure_offscreen_gl()
    spec = mujoco.MjSpec.from_string(urdf_for_mujoco(kin.text))
    root = spec.body(kin.tree.root)
    root.add_freejoint(name="harmon_root")
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[2] = LIFT
    mujoco.mj_forward(model, data)
    pairs = set()
    for k in range(data.ncon):
        contact = data.contact[k]
        a, b = (model.body(model.geom_bodyid[g]).name for g in (contact.geom1, contact.geom2))
        if a != b and not (a in hands and b in hands):
            pairs.add(tuple(sorted((a, b))))
    return [list(p) for p in sorted(pairs)]
