"""Named arm directions (the pose vocabulary the arm actions are built from) and mirroring to either side."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from harmon.geometry import unit

if TYPE_CHECKING:
    from harmon.motion.generators.composer.synth.buffer import PoseBuffer


def mirror(v: np.ndarray, side: int) -> np.ndarray:
    """A left-side direction or point expressed for ``side`` (1 = right mirrors y)."""
    v = np.array(v, dtype=np.float64)
    if side == 1:
        v[..., 1] = -v[..., 1]
    return v


# Named arm directions for the LEFT arm in the chest frame: (upper arm, forearm).
ARM_POSES: dict[str, tuple[np.ndarray, np.ndarray]] = {
    "rest": (unit((0.03, 0.13, -1.0)), unit((0.16, 0.06, -1.0))),
    "up": (unit((0.08, 0.2, 1.0)), unit((0.06, 0.12, 1.0))),
    "forward": (unit((1.0, 0.06, 0.04)), unit((1.0, 0.02, 0.06))),
    "side": (unit((0.0, 1.0, 0.1)), unit((0.0, 1.0, 0.14))),
    "diagonal_up": (unit((0.5, 0.6, 0.62)), unit((0.45, 0.5, 0.74))),
    "forward_down": (unit((0.7, 0.1, -0.7)), unit((0.75, 0.05, -0.65))),
    "back": (unit((-0.5, 0.15, -0.85)), unit((-0.45, 0.1, -0.9))),
    "run": (unit((-0.05, 0.12, -1.0)), unit((0.9, -0.05, 0.35))),
    "bent": (unit((0.1, 0.14, -1.0)), unit((1.0, 0.05, 0.15))),  # elbow bent at a right angle, forearm ahead
    "hook": (unit((0.55, 0.65, 0.15)), unit((0.45, -0.85, 0.05))),  # elbow out and bent, the fist swung across
}


def rest_arm(side: int) -> tuple[np.ndarray, np.ndarray]:
    u, f = ARM_POSES["rest"]
    return mirror(u, side), mirror(f, side)


def arm_pose(name: str, side: int) -> tuple[np.ndarray, np.ndarray]:
    u, f = ARM_POSES[name]
    return mirror(u, side), mirror(f, side)


def swing_arm(buf: PoseBuffer, side: int, angle: np.ndarray) -> None:
    """Rotate one arm about the chest's lateral axis by ``angle`` (T,) [rad], + forward."""
    c, s = np.cos(angle), np.sin(angle)
    for arr in (buf.arm_upper[side], buf.arm_lower[side]):
        x, z = arr[:, 0].copy(), arr[:, 2].copy()
        # rotation about +y by -angle moves the hanging arm (-z) toward +x
        arr[:, 0] = c * x - s * z
        arr[:, 2] = s * x + c * z
