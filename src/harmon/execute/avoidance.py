"""Keeping the arms out of the body: shoulder abduction where a target pose self-collides.

A retargeted human motion often brushes the robot's bulkier collision shapes (hands past the
thighs while walking, palms through each other when clapping, a forearm through the chest). Sent
as is, the real arm would hit itself. For every control tick whose pose puts an arm or hand into
another body part (the other arm included; contacts within one arm are left to its joint limits),
the shoulder of that arm is abducted (rolled outward, away from the body: the spec's
``arms.SIDE.shoulder_roll`` joint, in the direction of its ``abduction`` sign) in small steps until the
pose is free or ``max_offset_deg`` is reached. The offsets are spread over neighbouring ticks
(moving maximum, then smoothing) so the correction fades in and out, and the joint envelope is
applied afterwards. What could not be freed is left to the final collision report.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.ndimage import gaussian_filter1d, maximum_filter1d

from harmon.execute.collisions import SelfCollisionChecker
from harmon.robots.model import RobotModel

SIDES = ("left", "right")


@dataclass(frozen=True)
class AvoidanceConfig:
    enabled: bool = True
    resolution_deg: float = 1.5  # [deg] precision of the abduction search
    clearance_deg: float = 3.0  # [deg] added to the smallest abduction that frees the pose
    max_offset_deg: float = 25.0  # [deg] most a shoulder is rolled outward; beyond, the pose is reported
    spread_s: float = 0.3  # [s] width over which an offset fades in and out


def _side_pairs(checker: SelfCollisionChecker, side: str) -> np.ndarray:
    """Active pairs with one geometry on ``side``'s arm or hand and the other elsewhere."""
    own = {f"{side}_arm", f"{side}_hand"}
    out = []
    for k in checker.active:
        a, b = checker.pair_index[k]
        pa, pb = checker.parts[a] in own, checker.parts[b] in own
        if pa != pb:
            out.append(k)
    return np.array(out, dtype=int)


def avoid_self_collisions(
    robot: RobotModel,
    checker: SelfCollisionChecker,
    root_pos: np.ndarray,
    root_quat: np.ndarray,
    joint_pos: np.ndarray,
    rate: float,
    config: AvoidanceConfig = AvoidanceConfig(),
) -> tuple[np.ndarray, dict]:
    """(N, J) joint targets with shoulders abducted where needed, and what was done.

    Per colliding tick, the smallest common abduction of the colliding arms that frees the pose is
    found by bisection, then ``clearance_deg`` is added so that the envelope applied afterwards
    (which may shift the arm slightly) does not bring the contact back.
    """
    n = len(joint_pos)
    if not config.enabled or n == 0:
        return joint_pos, {"enabled": config.enabled, "ticks_adjusted": 0}
    arms = {side: robot.spec.arms.side(side) for side in SIDES}  # shoulder roll joint and its outward sign
    roll = {side: robot.index(arms[side].shoulder_roll) for side in SIDES}
    sign = {side: float(arms[side].abduction) for side in SIDES}
    pairs = {side: _side_pairs(checker, side) for side in SIDES}
    cap, resolution = np.deg2rad(config.max_offset_deg), np.deg2rad(config.resolution_deg)
    q = robot.to_q(root_pos, root_quat, joint_pos)
    offsets = np.zeros((n, len(SIDES)))  # [rad] per tick, per side

    def collides(qt: np.ndarray, sides: list[str]) -> bool:
        return any(checker.collides(qt, pairs[side]) for side in sides)

    def abducted(t: int, sides: list[str], delta: float) -> np.ndarray:
        qt = q[t].copy()
        for side in sides:
            j = roll[side]
            qt[7 + j] = np.clip(joint_pos[t, j] + sign[side] * delta, robot.lower[j], robot.upper[j])
        return qt

    unresolved = 0
    for t in range(n):
        sides = [side for side in SIDES if checker.collides(q[t], pairs[side])]
        if not sides:
            continue
        if collides(abducted(t, sides, cap), sides):
            unresolved += 1  # abduction does not free this pose (a hand on the head, say): report it
            continue
        lo, hi = 0.0, cap
        while hi - lo > resolution:
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if not collides(abducted(t, sides, mid), sides) else (mid, hi)
        for side in sides:
            offsets[t, SIDES.index(side)] = min(hi + np.deg2rad(config.clearance_deg), cap)
    out = joint_pos.copy()
    width = max(int(round(config.spread_s * rate)), 1)
    summary: dict[str, Any] = {
        "enabled": True,
        "ticks_adjusted": int(np.count_nonzero(offsets.max(axis=1) > 0)),
        "ticks_unresolved": unresolved,
        "max_offset_deg": {},
    }
    for k, side in enumerate(SIDES):
        raw = offsets[:, k]
        smooth = raw
        if np.any(raw > 0):
            spread = maximum_filter1d(raw, size=2 * width + 1, mode="nearest")
            smooth = np.maximum(gaussian_filter1d(spread, sigma=width / 2.0, mode="nearest"), raw)
            j = roll[side]
            out[:, j] = np.clip(joint_pos[:, j] + sign[side] * smooth, robot.lower[j], robot.upper[j])
        summary["max_offset_deg"][side] = round(float(np.rad2deg(smooth.max())), 2)
    return out, summary
