"""Footsteps from the locomotion commands, inside the robot's step limits.

The commands of ``locomotion.json`` integrated from where the robot stands when the walk starts
give the pelvis pose the walking controller is asked to reach at each time: ``path(t)`` =
``(x, y, yaw)``. Steps alternate at a fixed period ``T`` (single + double support). Step ``i``
lands at ``t_i`` and is aimed where its foot would be under the commanded pelvis half a period
later (when the body passes over it): ``path(t_i + T / 2)`` composed with that foot's offset from
the pelvis at the start, set ``spacing`` apart sideways. A step is measured in the frame of the other (standing) foot turned back
by that foot's own yaw off the pelvis (the walking heading there: a toed-out foot is not the
direction of travel), the new foot's own toe-out taken out, and clipped there: forward
``step_length``, backward ``step_back``, sideways no closer than the feet spacing and no wider than
``step_width`` beyond it, turn ``step_yaw``. Where the commands run faster than the steps can, the
aim is instead the latest point of the path one unclipped step reaches: the robot follows the
commanded path at its own pace rather than cutting across it. After the commands end, steps
continue toward the final commanded pose until both feet are within 2 cm and 3 degrees of it (at
most ``max_extra`` steps), the last one bringing the feet side by side.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from harmon.robots.spec_parts import Walking

SIDES = ("left", "right")
ARRIVED_M = 0.02  # [m] a foot this close to its final aim needs no more steps
ARRIVED_RAD = np.deg2rad(3.0)
CROSS_MARGIN = 0.02  # [m] a foot may come this much closer to the other than the spacing


@dataclass(frozen=True)
class Footstep:
    side: str  # "left" | "right"
    pose: np.ndarray  # (3,) x, y [m], yaw [rad] of the foot frame on the floor
    time: float  # [s] after the walk's start when the foot is down (0 for the two starting feet)


def compose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Planar pose ``a`` then ``b`` expressed in ``a``: (x, y, yaw)."""
    c, s = np.cos(a[2]), np.sin(a[2])
    return np.array([a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2]])


def relative(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Planar pose ``b`` in the frame of ``a``."""
    c, s = np.cos(a[2]), np.sin(a[2])
    d = b[:2] - a[:2]
    return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], _wrap(b[2] - a[2])])


def _wrap(angle: float) -> float:
    return float((angle + np.pi) % (2 * np.pi) - np.pi)


def clip_step(step: np.ndarray, side: str, spacing: float, limits: Walking) -> np.ndarray:
    """``step`` (x, y, yaw) of foot ``side`` in the other foot's frame, clipped to the limits
    (:meth:`Walking.for_leg` filled)."""
    sign = 1.0 if side == "left" else -1.0
    x = float(np.clip(step[0], -limits.length("step_back"), limits.length("step_length")))
    lateral = float(np.clip(sign * step[1], spacing - CROSS_MARGIN, spacing + limits.length("step_width")))
    yaw = float(np.clip(step[2], -limits.step_yaw, limits.step_yaw))
    return np.array([x, sign * lateral, yaw])


def plan_footsteps(
    path: Callable[[float], np.ndarray],
    duration: float,
    feet: dict[str, np.ndarray],
    pelvis: np.ndarray,
    limits: Walking,
    spacing: float,
    max_extra: int,
) -> list[Footstep]:
    """Footsteps for the commanded pelvis ``path`` over ``duration`` [s] (module docstring).

    ``feet``: side -> (3,) where each foot stands at the start; ``pelvis``: (3,) the pelvis then.
    """
    offsets = {side: relative(pelvis, feet[side]) for side in SIDES}
    for side, sign in zip(SIDES, (1.0, -1.0), strict=True):  # the feet walk ``spacing`` apart
        offsets[side][1] = sign * 0.5 * spacing
    period = limits.single_support_s + limits.double_support_s
    last = {side: feet[side].copy() for side in SIDES}
    side = _first_side(path, duration, pelvis)
    # the starting pair ends with the foot that stays: placo pairs consecutive footsteps into supports
    steps = [Footstep(s, feet[s].copy(), 0.0) for s in (side, "right" if side == "left" else "left")]
    t, reached, extra = limits.start_s + limits.single_support_s, 0.0, 0  # first landing
    while True:
        other = "right" if side == "left" else "left"
        nominal = min(t + 0.5 * period, duration)
        reached = _reachable(path, reached, nominal, offsets, last[other], side, spacing, limits)
        step = _step(compose(path(reached), offsets[side]), offsets, last[other], side, spacing, limits)
        last[side] = step
        steps.append(Footstep(side, step.copy(), t))
        if t + 0.5 * period >= duration:
            extra += 1
            final = {s: compose(path(duration), offsets[s]) for s in SIDES}
            if (_arrived(last, final) and extra >= 2) or extra >= max_extra:
                break
        side, t = other, t + period
    return steps


def _step(
    aim: np.ndarray, offsets: dict[str, np.ndarray], standing: np.ndarray, side: str, spacing: float, limits: Walking
) -> np.ndarray:
    """Where foot ``side`` lands aiming at ``aim``, the other standing at ``standing``: the step is
    measured along the walking heading there (the standing foot turned back by its own yaw off the
    pelvis; a toed-out foot would turn a sideways offset into a longer forward step)."""
    other = "right" if side == "left" else "left"
    frame = compose(standing, np.array([0.0, 0.0, -offsets[other][2]]))
    wanted = compose(relative(frame, aim), np.array([0.0, 0.0, -offsets[side][2]]))
    step = clip_step(wanted, side, spacing, limits)
    return compose(compose(frame, step), np.array([0.0, 0.0, offsets[side][2]]))


def _reachable(
    path: Callable[[float], np.ndarray],
    start: float,
    nominal: float,
    offsets: dict[str, np.ndarray],
    standing: np.ndarray,
    side: str,
    spacing: float,
    limits: Walking,
) -> float:
    """The latest time in [start, nominal] whose aim one step can reach unclipped (a walker slower
    than its commands follows their path at its own pace instead of cutting across it)."""

    def fits(tau: float) -> bool:
        aim = compose(path(tau), offsets[side])
        return bool(np.allclose(_step(aim, offsets, standing, side, spacing, limits), aim, atol=1e-3))

    if nominal <= start or fits(nominal):
        return nominal
    low, high = start, nominal
    for _ in range(20):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if fits(mid) else (low, mid)
    return low


def _arrived(feet: dict[str, np.ndarray], aims: dict[str, np.ndarray]) -> bool:
    return all(
        np.hypot(*(feet[s][:2] - aims[s][:2])) < ARRIVED_M and abs(_wrap(feet[s][2] - aims[s][2])) < ARRIVED_RAD
        for s in SIDES
    )


def _first_side(path: Callable[[float], np.ndarray], duration: float, pelvis: np.ndarray) -> str:
    """Step first with the foot on the side the path leaves toward (left on a tie)."""
    ahead = relative(pelvis, path(min(1.0, duration)))
    turn_or_shift = ahead[2] if abs(ahead[2]) > np.deg2rad(5.0) else ahead[1]
    return "right" if turn_or_shift < -1e-3 else "left"
