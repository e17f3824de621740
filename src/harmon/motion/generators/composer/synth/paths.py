"""Shapes of the paths a body walks: straight lines, arcs and circles, zigzags, figure eights, spirals.

A shape gives the body's heading along the path as a function of the share ``u`` of its length
(0 at the start, 1 at the end), relative to the heading at the start; the body travels along its
heading plus a fixed offset (0 forward, pi walking backward, pi/2 stepping to the left). Ground
points follow by integrating that direction over the length (``end_pose``, ``write_shape``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.timing import envelope, keys

CORNER = 0.3  # [m] of path on each side of a zigzag corner taken to turn
SAMPLES = 400  # points integrating a shape's end pose


@dataclass(frozen=True)
class PathShape:
    """One path: its kind, its length and the sizes that kind reads."""

    kind: str  # "line" | "arc" | "zigzag" | "figure_eight" | "spiral"
    length: float  # [m] along the path
    turn: float = 0.0  # [rad] arc: heading change (+ left); spiral: total turn; figure eight: sign of the first loop
    legs: int = 4  # zigzag: straight legs
    swing: float = 0.0  # [rad] zigzag: each leg's heading off the mean direction
    ratio: float = 1.0  # spiral: end radius / start radius (< 1 winds inward)

    def tightest_radius(self) -> float | None:
        """[m] the smallest radius the path curves with; None where it never curves (lines, zigzags)."""
        if self.kind == "arc" and self.turn:
            return self.length / abs(self.turn)
        if self.kind == "figure_eight":
            return self.length / (4.0 * np.pi)
        if self.kind == "spiral" and self.turn:
            start = 2.0 * self.length / (abs(self.turn) * (1.0 + self.ratio))
            return start * min(1.0, self.ratio)
        return None

    def heading(self, u: np.ndarray) -> np.ndarray:
        """(N,) [rad] heading change at shares ``u`` (N,) of the length."""
        u = np.clip(np.asarray(u, dtype=np.float64), 0.0, 1.0)
        if self.kind == "arc":
            return self.turn * u
        if self.kind == "zigzag":
            return self._zigzag(u)
        if self.kind == "figure_eight":
            loop = np.where(u < 0.5, 4.0 * np.pi * u, 4.0 * np.pi * (1.0 - u))
            return np.sign(self.turn or 1.0) * loop
        if self.kind == "spiral":
            return self._spiral(u)
        return np.zeros_like(u)

    def _zigzag(self, u: np.ndarray) -> np.ndarray:
        n = max(int(self.legs), 1)
        w = min(CORNER / max(self.length, 1e-6), 0.3 / n)  # share of the length turning at a corner
        times, values = [0.0], [0.0]
        for k in range(n):
            v = self.swing if k % 2 == 0 else -self.swing
            times += [k / n + (w if k == 0 else w / 2), (k + 1) / n - (w if k == n - 1 else w / 2)]
            values += [v, v]
        times.append(1.0)
        values.append(0.0)
        return keys(u, times, values)

    def _spiral(self, u: np.ndarray) -> np.ndarray:
        """Radius changing evenly with the angle turned: r(phi) = r0 (1 + (k - 1) phi / Phi), so the
        length walked to phi is r0 (phi + (k - 1) phi^2 / (2 Phi)); solved for phi."""
        total = abs(self.turn) or 4.0 * np.pi
        k = self.ratio
        s = u * total * (1.0 + k) / 2.0  # length walked, in units of the start radius
        a = (k - 1.0) / (2.0 * total)
        phi = s if abs(a) < 1e-9 else (-1.0 + np.sqrt(np.maximum(1.0 + 4.0 * a * s, 0.0))) / (2.0 * a)
        return np.sign(self.turn or 1.0) * phi


def straight(length: float) -> PathShape:
    return PathShape("line", float(length))


def end_pose(shape: PathShape, offset: float = 0.0) -> tuple[float, float, float]:
    """(x, y, heading change) [m, m, rad] at the end of ``shape`` walked from the origin facing +x,
    travelling at ``offset`` [rad] from the body's heading."""
    u = np.linspace(0.0, 1.0, SAMPLES + 1)
    yaw = shape.heading(u)
    mid = 0.5 * (yaw[1:] + yaw[:-1]) + offset
    ds = shape.length / SAMPLES
    return float(np.sum(np.cos(mid)) * ds), float(np.sum(np.sin(mid)) * ds), float(yaw[-1])


def write_shape(buf: PoseBuffer, start: float, end: float, shape: PathShape, offset: float, ramp_time: float) -> float:
    """Write the root path of ``shape`` walked over [start, end] [s] at ``offset`` [rad] from the
    body's heading, easing in and out over ``ramp_time`` [s]; returns the cruise speed [m/s]."""
    t = buf.t
    span = max(end - start, 1e-3)
    rt = min(ramp_time, span / 2.5)
    speed = envelope(t, start, end, rt)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) / buf.fps)])
    s = s * (shape.length / s[-1]) if s[-1] > 1e-9 else np.zeros_like(s)
    i0 = buf.frame(start)
    xy0, yaw0 = buf.root_xy[i0].copy(), float(buf.root_yaw[i0])
    s = np.maximum(s - s[i0], 0.0)
    yaw = yaw0 + shape.heading(s / max(shape.length, 1e-9))
    ds = np.diff(s, prepend=s[0])
    mid = 0.5 * (yaw + np.concatenate([[yaw[0]], yaw[:-1]])) + offset
    xy = xy0 + np.cumsum(ds[:, None] * np.stack([np.cos(mid), np.sin(mid)], axis=-1), axis=0)
    buf.root_xy[i0:] = xy[i0:]
    buf.root_yaw[i0:] = yaw[i0:]
    return shape.length / max(span - rt, 1e-3)
