"""Helpers shared by the arm gestures: keyframed arm paths that start and end at rest."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from harmon.geometry import unit
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.arm_poses import arm_pose, rest_arm
from harmon.motion.generators.composer.synth.buffer import PoseBuffer, sides_of
from harmon.motion.generators.composer.synth.timing import direction_keys, envelope

ArmPose = tuple[np.ndarray, np.ndarray]  # (upper-arm, forearm) unit directions, chest frame
BLEND = 0.15  # [s] blend from whatever the arm was doing into the gesture's first key
MAX_ARC = np.deg2rad(115.0)  # larger swings between keys go through an intermediate direction


def _angle(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.arccos(np.clip(np.dot(unit(a), unit(b)), -1.0, 1.0)))


def _via(a: np.ndarray, b: np.ndarray, side: int) -> np.ndarray:
    """A direction between ``a`` and ``b`` that passes in front of the body (and a bit outward)."""
    outward = np.array([0.0, 1.0 if side == 0 else -1.0, 0.0])
    return unit(unit(a) + unit(b) + 0.9 * np.array([1.0, 0.0, 0.0]) + 0.3 * outward)


def with_vias(times: list[float], poses: list[ArmPose], side: int) -> tuple[list[float], list[ArmPose]]:
    """Insert intermediate keys wherever consecutive directions are too far apart to slerp well."""
    out_t, out_p = [times[0]], [poses[0]]
    for k in range(1, len(times)):
        (ua, fa), (ub, fb) = out_p[-1], poses[k]
        if _angle(ua, ub) > MAX_ARC or _angle(fa, fb) > MAX_ARC:
            um = _via(ua, ub, side) if _angle(ua, ub) > MAX_ARC else unit(ua + ub)
            fm = _via(fa, fb, side) if _angle(fa, fb) > MAX_ARC else unit(fa + fb)
            out_t.append(0.5 * (out_t[-1] + times[k]))
            out_p.append((um, fm))
        out_t.append(times[k])
        out_p.append(poses[k])
    return out_t, out_p


def gesture(buf: PoseBuffer, side: int, start: float, end: float, inner: Sequence[tuple[float, ArmPose]]) -> None:
    """Move one arm from rest through ``inner`` keys (absolute times) and back to rest by ``end``."""
    rest = rest_arm(side)
    times = [start] + [float(k[0]) for k in inner] + [end]
    poses = [rest] + [k[1] for k in inner] + [rest]
    order = np.argsort(times, kind="stable")
    times = [min(max(times[i], start), end) for i in order]
    poses = [poses[i] for i in order]
    times, poses = with_vias(times, poses, side)
    upper = direction_keys(buf.t, times, [p[0] for p in poses])
    lower = direction_keys(buf.t, times, [p[1] for p in poses])
    buf.blend_arm(side, envelope(buf.t, start, end, BLEND), upper, lower)


def hold_keys(start: float, end: float, pose: ArmPose, rise: float, fall: float) -> list[tuple[float, ArmPose]]:
    """Keys reaching ``pose`` after ``rise`` [s] and leaving it ``fall`` [s] before the end."""
    span = max(end - start, 1e-3)
    rise = min(rise, 0.4 * span)
    fall = min(fall, 0.4 * span)
    return [(start + rise, pose), (end - fall, pose)]


def named(name: str, side: int) -> ArmPose:
    return arm_pose(name, side)


def rotate_about(pose: ArmPose, axis: np.ndarray, angle: float) -> ArmPose:
    """Both directions rotated by ``angle`` [rad] about the chest-frame ``axis``."""
    k = unit(np.asarray(axis, float))
    c, s = np.cos(angle), np.sin(angle)

    def rot(v: np.ndarray) -> np.ndarray:
        return v * c + np.cross(k, v) * s + k * np.dot(k, v) * (1 - c)

    return rot(pose[0]), rot(pose[1])


def limbs(action: Action, default: str = "right") -> tuple[int, ...]:
    return sides_of(action.side, default)


def tempo(action: Action) -> float:
    """Time factor: a faster action (speed > 1) takes proportionally less time."""
    return 1.0 / float(np.clip(action.speed, 0.4, 2.5))


def fit_count(span: float, fixed: float, period: float, count: int | None, least: int = 1) -> tuple[int, float]:
    """Repetitions and their period [s] for a window of ``span`` [s] with ``fixed`` [s] of transitions."""
    room = max(span - fixed, period * 0.5)
    if count is None:
        n = max(least, int(room / period + 1e-6))
    else:
        n = max(1, int(count))
    return n, room / n
