"""Execution settings a URDF lets us estimate: joint accelerations from efforts and inertias.

A joint's acceleration limit is taken as half its URDF effort over its largest own inertia (the
diagonal of Pinocchio's joint-space mass matrix, CRBA, at the zero and T poses), rounded down to
two significant figures and kept within [5, 400] rad/s^2 — the rule the GR1 specs' figures follow.
A group gets its slowest joint's figure; a joint at least twice as fast as its group gets its own.
Stiffness and armature cannot be read from a URDF: the generic per-group values are written and
marked as guesses.
"""

from __future__ import annotations

import math

from harmon.robots.infer.kinematics import Kinematics

LOWEST, HIGHEST = 5.0, 400.0  # [rad/s^2]
GENERIC = {  # group -> (kp [N m/rad], armature [kg m^2]) for a ~1.5 m electric humanoid
    "legs": (600.0, 0.1),
    "waist": (600.0, 0.1),
    "head": (60.0, 0.005),
    "left_arm": (300.0, 0.02),
    "right_arm": (300.0, 0.02),
    "left_hand": (3.0, 0.0005),
    "right_hand": (3.0, 0.0005),
}


def _round_down(value: float) -> float:
    if value <= 0 or not math.isfinite(value):
        return LOWEST
    digits = 10 ** (math.floor(math.log10(value)) - 1)
    return float(min(max(math.floor(value / digits) * digits, LOWEST), HIGHEST))


def accelerations(kin: Kinematics, joints: tuple[str, ...], poses: list[dict[str, float]]) -> dict[str, float]:
    """Joint -> [rad/s^2] estimated acceleration limit; joints without a URDF effort are left out."""
    configurations = [kin.configuration(p) for p in poses]
    out = {}
    for joint in joints:
        effort = kin.effort(joint)
        if effort <= 0:
            continue
        inertia = max(kin.inertia(joint, q) for q in configurations)
        out[joint] = _round_down(0.5 * effort / max(inertia, 1e-9))
    return out


def group_settings(groups: dict[str, tuple[str, ...]], acc: dict[str, float]) -> tuple[dict, dict]:
    """(group -> settings, joint -> settings): the slowest joint per group, faster joints their own."""
    by_group, by_joint = {}, {}
    for group, joints in groups.items():
        if not joints:
            continue
        kp, armature = GENERIC[group]
        entry: dict[str, float] = {"kp": kp, "armature": armature}
        known = [acc[j] for j in joints if j in acc]
        if known:
            entry = {"acceleration": min(known), **entry}
            for joint in joints:
                if joint in acc and acc[joint] >= 2 * entry["acceleration"]:
                    by_joint[joint] = {"acceleration": acc[joint]}
        by_group[group] = entry
    return by_group, by_joint
