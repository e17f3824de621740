"""Ballistic flights: the centre of mass between take-off and landing falls freely.

Over a flight the CoM is replaced by the one arc with gravity's acceleration that leaves the
take-off frame's CoM and reaches the landing frame's (constant horizontal velocity, a parabola
vertically), so take-off and landing stay where and when the motion has them. The arc's velocity
at take-off and landing generally differs from the motion's; the difference is taken up over
``BLEND_S`` of stance before take-off (a push-off) and after landing (an absorption) by a cubic
that starts and ends at zero, flat at its far end, whose step next to the flight matches the arc's.
"""

from __future__ import annotations

import numpy as np

from harmon.dynamics.contacts import runs

GRAVITY = 9.81  # [m/s^2]
BLEND_S = 0.2  # [s] stance over which take-off and landing velocities are matched


def _arc(com: np.ndarray, a: int, b: int, fps: float) -> np.ndarray:
    """(b - a + 1, 3) [m] the ballistic arc from ``com[a]`` to ``com[b]`` (frames a..b)."""
    k = np.arange(a, b + 1)
    u = (k - a) / (b - a)
    arc = com[a] + np.outer(u, com[b] - com[a])
    arc[:, 2] += 0.5 * GRAVITY * (k - a) * (b - k) / fps**2
    return arc


def _blend(slope: np.ndarray, frames: int, fps: float, before: bool) -> np.ndarray:
    """(frames, 3) [m] a cubic over ``frames`` that is 0 at both ends and flat at the far one, scaled so
    that its last step into the flight (its first out of it) is ``slope`` (3,) [m/s] (``before``: the
    flight follows)."""
    s = np.arange(frames) / frames if before else np.arange(1, frames + 1) / frames
    shape = s * s * (s - 1.0) if before else s * (1.0 - s) ** 2
    step = -shape[-1] if before else shape[0]  # the cubic's step next to the flight, per unit
    return np.outer(shape / max(step, 1e-9), slope / fps)


def ballistic_correction(com: np.ndarray, flight: np.ndarray, fps: float) -> np.ndarray:
    """(T, 3) [m] what to add to ``com`` (T, 3) so that every run of ``flight`` (T,) is ballistic."""
    n = len(com)
    delta = np.zeros((n, 3))
    spans = runs(flight)
    width = max(2, int(round(BLEND_S * fps)))
    for i, (start, end) in enumerate(spans):
        a, b = start - 1, end  # take-off and landing frames
        if a < 0 or b >= n:
            continue  # a motion that begins or ends in the air keeps that part
        arc = _arc(com, a, b, fps)
        delta[a : b + 1] += arc - com[a : b + 1]
        v_arc = (arc[1] - arc[0]) * fps, (arc[-1] - arc[-2]) * fps  # [m/s] at take-off, landing
        v_com = (com[a + 1] - com[a]) * fps, (com[b] - com[b - 1]) * fps  # the same differences
        previous_end = spans[i - 1][1] if i else 0
        next_start = spans[i + 1][0] - 1 if i + 1 < len(spans) else n
        pre = min(width, a - previous_end)
        post = min(width, next_start - b - 1)
        if pre > 0:
            delta[a - pre : a] += _blend(v_arc[0] - v_com[0], pre, fps, before=True)
        if post > 0:
            delta[b + 1 : b + 1 + post] += _blend(v_arc[1] - v_com[1], post, fps, before=False)
    return delta


__all__ = ["BLEND_S", "ballistic_correction"]
