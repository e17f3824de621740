"""Foot placements: each foot is planted until a move lifts it, so a stance foot never slides."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from harmon.geometry import rpy_to_matrix
from harmon.motion.generators.composer.synth.timing import keys, minjerk

LAND_PITCH = np.deg2rad(-10.0)  # [rad] toes up at heel strike
FLATTEN = 0.1  # [s] heel strike to foot flat


@dataclass(frozen=True)
class FootMove:
    """One lift of a foot: from a planted ankle position to the next (or back to the same)."""

    t0: float  # [s] lift-off
    t1: float  # [s] touch-down
    start: np.ndarray  # (3,) [m] planted ankle position before
    end: np.ndarray  # (3,) [m] planted ankle position after
    yaw0: float  # [rad] foot heading before
    yaw1: float  # [rad] foot heading after
    lift: float = 0.08  # [m] ankle clearance at mid-swing (step moves)
    heel_rise: float = 0.0  # [rad] toe-off pitch reached at lift-off; 0 lifts the foot flat
    heel_time: float = 0.0  # [s] duration of the heel rise before lift-off
    path: tuple[tuple[float, tuple[float, float, float], float], ...] = ()  # (u, ankle [m], pitch [rad]) keys

    def overlaps(self, other: FootMove) -> bool:
        return self.t0 - self.heel_time < other.t1 and other.t0 - other.heel_time < self.t1


@dataclass
class FootPlan:
    """Where one foot is over time (world frame)."""

    side: int  # 0 left, 1 right
    home: np.ndarray  # (3,) [m] initial ankle position
    yaw: float = 0.0  # [rad] initial heading
    moves: list[FootMove] = field(default_factory=list)

    def placement(self, t: float) -> tuple[np.ndarray, float]:
        """Planted ankle position and heading after every move that ended by ``t``."""
        pos, yaw = self.home, self.yaw
        for m in self.moves:
            if m.t1 <= t + 1e-9:
                pos, yaw = m.end, m.yaw1
        return pos.copy(), yaw

    def free_from(self) -> float:
        """[s] end of the last move."""
        return max((m.t1 for m in self.moves), default=-np.inf)

    def add(self, move: FootMove) -> bool:
        """Add a move unless it overlaps one already planned."""
        if any(move.overlaps(m) for m in self.moves):
            return False
        self.moves.append(move)
        self.moves.sort(key=lambda m: m.t0)
        return True

    def render(self, t: np.ndarray, foot_offset: np.ndarray) -> tuple[np.ndarray, ...]:
        """Per-frame ankle (T, 3), yaw (T,), pitch (T,) and contact (T,) bool."""
        n = len(t)
        ankle = np.broadcast_to(self.home, (n, 3)).copy()
        yaw = np.full(n, self.yaw)
        pitch = np.zeros(n)
        contact = np.ones(n, dtype=bool)
        for m in self.moves:
            after = t >= m.t1
            ankle[after] = m.end
            yaw[after] = m.yaw1
            if m.heel_rise > 0 and m.heel_time > 0:
                sel = (t >= m.t0 - m.heel_time) & (t < m.t0)
                theta = m.heel_rise * minjerk((t[sel] - (m.t0 - m.heel_time)) / m.heel_time)
                ankle[sel] = _heel_raised(m.start, m.yaw0, theta, foot_offset)
                pitch[sel] = theta
            sel = (t >= m.t0) & (t < m.t1)
            if np.any(sel):
                u = (t[sel] - m.t0) / max(m.t1 - m.t0, 1e-6)
                a, y, p = _swing(m, u, foot_offset)
                ankle[sel], yaw[sel], pitch[sel] = a, y, p
                contact[sel] = False
            flat = (t >= m.t1) & (t < m.t1 + FLATTEN)
            if not m.path:
                pitch[flat] = LAND_PITCH * (1.0 - minjerk((t[flat] - m.t1) / FLATTEN))
        return ankle, yaw, pitch, contact


def _heel_raised(ankle: np.ndarray, yaw: float, theta: np.ndarray, foot_offset: np.ndarray) -> np.ndarray:
    """(K, 3) ankle positions when the foot pivots by ``theta`` (K,) about its planted toe."""
    heading = rpy_to_matrix(np.array([0.0, 0.0, yaw]))
    toe = ankle + heading @ foot_offset
    zero = np.zeros_like(theta)
    rot = rpy_to_matrix(np.stack([zero, theta, np.full_like(theta, yaw)], axis=-1))
    return toe - np.einsum("kij,j->ki", rot, foot_offset)


def _swing(m: FootMove, u: np.ndarray, foot_offset: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    yaw = m.yaw0 + (m.yaw1 - m.yaw0) * minjerk(u)
    start, pitch0 = m.start, 0.0
    if m.heel_rise > 0:
        start = _heel_raised(m.start, m.yaw0, np.array([m.heel_rise]), foot_offset)[0]
        pitch0 = m.heel_rise
    if m.path:
        us = [0.0] + [k[0] for k in m.path] + [1.0]
        pts = [start] + [np.asarray(k[1]) for k in m.path] + [m.end]
        pitches = [pitch0] + [k[2] for k in m.path] + [0.0]
        return keys(u, us, pts), yaw, keys(u, us, pitches)
    s = minjerk(u)[:, None]
    ankle = start + (m.end - start) * s
    ankle[:, 2] += (
        m.lift * np.sin(np.pi * np.clip(u, 0, 1) ** 0.85) ** 1.2
    )  # knee flexes early: peak at 44 % of the swing
    pitch = np.where(
        u < 0.75,
        pitch0 + (LAND_PITCH * 0.5 - pitch0) * minjerk(u / 0.75),
        LAND_PITCH * 0.5 + LAND_PITCH * 0.5 * minjerk((u - 0.75) / 0.25),
    )
    return ankle, yaw, pitch
