"""After solving: a swinging foot that would dig into the floor is lifted over a window in seconds,
so that the same motion at 20 and at 120 frames per second lifts it alike."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.retarget import IkConfig
from harmon.retarget.placement import raise_swing_feet
from harmon.retarget.targets import IkTargets

CONFIG = IkConfig()


def _lift(fps: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Times (T,) [s], sink (T,) [m] and lift (T,) [m] of a left foot swinging from 0.5 s to 2 s whose
    sole would sink up to 2 cm between 1.0 s and 1.3 s."""
    t = np.arange(0.0, 2.5, 1.0 / fps)
    n = len(t)
    bump = np.where((t > 1.0) & (t < 1.3), np.sin(np.pi * (t - 1.0) / 0.3) ** 2, 0.0)
    soles = {"left": -0.02 * bump, "right": np.zeros(n)}  # [m] lowest sole corners
    stance = {"left": (t < 0.5) | (t >= 2.0), "right": np.ones(n, dtype=bool)}
    targets = IkTargets(
        fps=fps,
        positions={"l_ankle": np.zeros((n, 3)), "r_ankle": np.zeros((n, 3))},
        rotations={},
        stance=stance,
    )
    raised = raise_swing_feet(targets, soles, np.zeros(n), CONFIG)
    assert raised is not None
    return t, -soles["left"], raised[0].positions["l_ankle"][:, 2]


@pytest.mark.parametrize("fps", [20.0, 120.0])
def test_the_lift_starts_half_the_window_before_the_sole_would_sink(fps):
    t, sink, lift = _lift(fps)
    sinks, lifted = t[sink > 1e-6], t[lift > 0]
    lead, trail = sinks[0] - lifted[0], lifted[-1] - sinks[-1]  # [s]
    half = CONFIG.lift_window / 2
    assert abs(lead - half) <= 0.5 / fps + 1e-9 and abs(trail - half) <= 0.5 / fps + 1e-9, (lead, trail)
    assert 100 * lift.max() == pytest.approx(100 * (sink.max() + CONFIG.lift_margin), abs=0.1)  # [cm]


def test_20_and_120_fps_lift_the_swinging_foot_alike():
    """A window of 7 frames lifted the foot from 0.15 s before the sink at 20 fps but 0.025 s at 120 fps."""
    t20, _, lift20 = _lift(20.0)
    t120, _, lift120 = _lift(120.0)
    start20, start120 = t20[lift20 > 0][0], t120[lift120 > 0][0]
    assert abs(start20 - start120) <= 0.05  # [s] one frame at 20 fps
    assert 1000 * np.abs(lift20 - np.interp(t20, t120, lift120)).mean() < 1.0  # [mm] on average
    assert abs(lift20.max() - lift120.max()) < 0.001  # [m]
