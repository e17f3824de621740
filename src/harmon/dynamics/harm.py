"""What a filtered motion must not do that the motion it came from did not: break a flight into
several (a counted jump would be counted twice), push a sole deeper into the floor than the
output contract allows, or move a joint faster than its URDF velocity limit. The filter keeps such a motion as it was, with the reason."""

from __future__ import annotations

import numpy as np

from harmon.robots.model import RobotModel
from harmon.thresholds import threshold
from harmon.types import RobotMotion

LEVELS = (0.01, 0.02, 0.03, 0.05)  # [m] sole clearances at which flights are counted
DEEPER = 0.005  # [m] a sole this much deeper than before, past the contract's depth, is harm
SPEED_SLACK = 1.001  # [-] a joint faster than its velocity limit by more than this share violates it


def takeoffs(height: np.ndarray, level: float) -> int:
    """How many times both soles (heights (T, 2) [m]) rise above ``level``."""
    air = height.min(axis=1) > level
    return int(air[0]) + int(np.sum(np.diff(air.astype(int)) == 1)) if len(air) else 0


def flight_harm(before: np.ndarray, after: np.ndarray) -> str:
    """Why sole heights ``after`` (T, 2) [m] break the flights of ``before`` apart, or ""."""
    for level in LEVELS:
        was, now = takeoffs(before, level), takeoffs(after, level)
        if now > was:
            return f"its flights would break up ({now} take-offs with both soles {100 * level:.0f} cm up, not {was})"
    return ""


def depth_harm(before: np.ndarray, after: np.ndarray) -> str:
    """Why sole heights ``after`` (T, 2) [m] sink past the output contract's depth where ``before``
    did not, or ""."""
    limit = threshold("feet.penetration_max_cm").value / 100.0
    was, now = max(0.0, -float(before.min(initial=0.0))), max(0.0, -float(after.min(initial=0.0)))
    if now > limit and now > was + DEEPER:
        return f"a sole would sink {100 * now:.1f} cm into the floor (at most {100 * limit:.0f} cm, {100 * was:.1f} before)"
    return ""


def speed_harm(robot: RobotModel, before: RobotMotion, after: RobotMotion) -> str:
    """Why ``after`` moves a joint faster than its URDF velocity limit more often than ``before``
    did (the count ``harmon check`` fails), or ""."""
    cols = robot.indices(robot.actuated_names)
    limit = robot.velocity[cols]
    counts = []
    for motion in (before, after):
        q = robot.reorder(motion)[:, cols]
        ratio = np.abs(np.diff(q, axis=0)) * motion.fps / limit if len(q) > 1 else np.zeros((0, len(cols)))
        counts.append((int(np.sum(ratio > SPEED_SLACK)), ratio))
    (was, _), (now, ratio) = counts
    if now <= was:
        return ""
    t, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    name, speed = robot.actuated_names[j], float(ratio[t, j] * limit[j])
    return f"its legs would move faster than their limits ({name} {speed:.2f} rad/s > {limit[j]:.2f} at frame {t + 1})"


__all__ = ["depth_harm", "flight_harm", "speed_harm", "takeoffs"]
