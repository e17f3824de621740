"""Link pairs whose collision shapes already touch at the zero pose: the spec's ``collisions.ignore``.

Such pairs (a head shell resting on the chest plate, overlapping forearm links) say nothing about a
motion: the self-collision check skips them and the simulation excludes them, where MuJoCo would
otherwise push the links apart for the whole run. Pairs inside one hand are excluded by the hand
anyway and are not listed; parent and child links never collide in MuJoCo.
"""

from __future__ import annotations

from harmon.robots.infer.kinematics import Kinematics

LIFT = 5.0  # [m] the robot is hung this high so that nothing touches the floor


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
