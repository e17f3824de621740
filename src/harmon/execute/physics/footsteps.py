"""Footsteps from the locomotion commands, inside the robot's step limits.

The commands of ``locomotion.json`` integrated from where the robot stands when the walk starts
give the pelvis pose the walking controller is asked to reach at each time: ``path(t)`` =
``(x, y, yaw)``. Steps alternate at a fixed period ``T`` (single + double support). Step ``i``
lands at ``t_i`` and is aimed where its foot would be under the commanded pelvis half a period
later (when the body passes over it): ``path(t_i + T / 2)`` composed with that foot's offset from
the pelvis at the start. The aim is expressed in the frame of the other (standing) foot and
clipped there: forward ``step_length``, backward ``step_back``, sideways no closer than the feet
spacing and no wider than ``step_width`` beyond it, turn ``step_yaw``. After the commands end, steps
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
    period = limits.single_support_s + limits.double_support_s
    last = {side: feet[side].copy() for side in SIDES}
    side = _first_side(path, duration, pelvis)
    # the starting pair ends with the foot that stays: placo pairs consecutive footsteps into supports
    steps = [Footstep(s, feet[s].copy(), 0.0) for s in (side, "right" if side == "left" else "left")]
    t = limits.start_s + limits.single_support_s  # first landing
    extra = 0
    while True:
        moving = t + 0.5 * period < duration
        aim = compose(path(min(t + 0.5 * period, duration)), offsets[side])
        other = "right" if side == "left" else "left"
        step = clip_step(relative(last[other], aim), side, spacing, limits)
        last[side] = compose(last[other], step)
        steps.append(Footstep(side, last[side].copy(), t))
        if not moving:
            extra += 1
            final = {s: compose(path(duration), offsets[s]) for s in SIDES}
            if (_arrived(last, final) and extra >= 2) or extra >= max_extra:
                break
        side, t = other, t + period
    return steps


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
