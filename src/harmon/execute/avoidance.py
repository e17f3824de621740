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

from harmon.robots.model import RobotModel
from harmon.robots.self_collision import self_collision_model

SIDES = ("left", "right")


@dataclass(frozen=True)
class AvoidanceConfig:
    enabled: bool = True
    resolution_deg: float = 1.5  # [deg] precision of the abduction search
    clearance_deg: float = 3.0  # [deg] added to the smallest abduction that frees the pose
    max_offset_deg: float = 25.0  # [deg] most a shoulder is rolled outward; beyond, the pose is reported
    spread_s: float = 0.3  # [s] width over which an offset fades in and out


class _Abduction:
    """The shoulder-roll search of one pose: which arms collide and how far to roll them outward."""

    def __init__(self, robot: RobotModel, q: np.ndarray, joint_pos: np.ndarray, config: AvoidanceConfig) -> None:
        self.robot, self.q, self.joint_pos = robot, q, joint_pos  # (N, nq), (N, J) [rad]
        self.model = self_collision_model(robot)
        arms = {side: robot.spec.arms.side(side) for side in SIDES}  # shoulder roll joint and its outward sign
        self.roll = {side: robot.index(arms[side].shoulder_roll) for side in SIDES}
        self.sign = {side: float(arms[side].abduction) for side in SIDES}
        self.pairs = {side: self.model.pairs_between({f"{side}_arm", f"{side}_hand"}) for side in SIDES}
        self.cap, self.resolution = np.deg2rad(config.max_offset_deg), np.deg2rad(config.resolution_deg)
        self.clearance = np.deg2rad(config.clearance_deg)

    def colliding(self, t: int) -> list[str]:
        """The sides whose arm or hand touches another body part at tick ``t``."""
        return [side for side in SIDES if self.model.collides(self.q[t], self.pairs[side])]

    def _collides(self, t: int, sides: list[str], delta: float) -> bool:
        qt = self.q[t].copy()
        for side in sides:
            j = self.roll[side]
            qt[7 + j] = np.clip(
                self.joint_pos[t, j] + self.sign[side] * delta, self.robot.lower[j], self.robot.upper[j]
            )
        return any(self.model.collides(qt, self.pairs[side]) for side in sides)

    def offset(self, t: int, sides: list[str]) -> float | None:
        """[rad] the smallest common abduction of ``sides`` that frees tick ``t`` (by bisection) plus the
        clearance, or None when even the largest does not (a hand on the head, say)."""
        if self._collides(t, sides, self.cap):
            return None
        lo, hi = 0.0, self.cap
        while hi - lo > self.resolution:
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if not self._collides(t, sides, mid) else (mid, hi)
        return min(hi + self.clearance, self.cap)


def _spread(raw: np.ndarray, width: int) -> np.ndarray:
    """(N,) [rad] per-tick offsets spread over ``width`` ticks: a moving maximum, then smoothed."""
    if not np.any(raw > 0):
        return raw
    spread = maximum_filter1d(raw, size=2 * width + 1, mode="nearest")
    return np.maximum(gaussian_filter1d(spread, sigma=width / 2.0, mode="nearest"), raw)


def avoid_self_collisions(
    robot: RobotModel,
    root_pos: np.ndarray,
    root_quat: np.ndarray,
    joint_pos: np.ndarray,
    rate: float,
    config: AvoidanceConfig = AvoidanceConfig(),
) -> tuple[np.ndarray, dict]:
    """(N, J) joint targets with shoulders abducted where needed, and what was done.

    Per colliding tick, the smallest common abduction of the colliding arms that frees the pose is
    found by bisection, then ``clearance_deg`` is added so that the envelope applied afterwards
    (which may shift the arm slightly) does not bring the contact back. Collisions are those of the
    robot's self-collision model (``harmon.robots.self_collision``).
    """
    n = len(joint_pos)
    if not config.enabled or n == 0:
        return joint_pos, {"enabled": config.enabled, "ticks_adjusted": 0}
    search = _Abduction(robot, robot.to_q(root_pos, root_quat, joint_pos), joint_pos, config)
    offsets = np.zeros((n, len(SIDES)))  # [rad] per tick, per side
    unresolved = 0
    for t in range(n):
        sides = search.colliding(t)
        found = search.offset(t, sides) if sides else 0.0
        if found is None:
            unresolved += 1  # abduction does not free this pose: left to the final report
            continue
        for side in sides:
            offsets[t, SIDES.index(side)] = found
    out = joint_pos.copy()
    width = max(int(round(config.spread_s * rate)), 1)
    shown: dict[str, float] = {}
    for k, side in enumerate(SIDES):
        smooth = _spread(offsets[:, k], width)
        j = search.roll[side]
        if np.any(smooth > 0):
            out[:, j] = np.clip(joint_pos[:, j] + search.sign[side] * smooth, robot.lower[j], robot.upper[j])
        shown[side] = round(float(np.rad2deg(smooth.max())), 2)
    adjusted = int(np.count_nonzero(offsets.max(axis=1) > 0))
    summary: dict[str, Any] = {"enabled": True, "ticks_adjusted": adjusted, "ticks_unresolved": unresolved}
    return out, {**summary, "max_offset_deg": shown}
