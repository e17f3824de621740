"""The idle motion a standing person always has: breathing, a slow weight sway, small drifts."""

from __future__ import annotations

import numpy as np

from harmon.motion.generators.composer.synth.arm_poses import swing_arm
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.timing import smooth_noise


def add_idle(buf: PoseBuffer, rng: np.random.Generator, level: float = 1.0) -> None:
    """Breathing, a slow weight sway and small drifts of head and arms (in place)."""
    t = buf.t
    breath_f = rng.uniform(0.22, 0.3)  # [Hz]
    breath = np.sin(2 * np.pi * breath_f * t + rng.uniform(0, 2 * np.pi))
    buf.spine[:, 1] += level * np.deg2rad(0.8) * breath
    buf.collar += level * np.deg2rad(0.8) * (0.5 + 0.5 * breath)[None]
    buf.pelvis_shift[:, 1] += level * smooth_noise(t, rng, 0.12, 0.012)
    buf.pelvis_shift[:, 0] += level * smooth_noise(t, rng, 0.09, 0.006)
    buf.pelvis_ang[:, 0] += level * smooth_noise(t, rng, 0.12, np.deg2rad(0.8))
    buf.neck[:, 1] += level * smooth_noise(t, rng, 0.1, np.deg2rad(2.0))
    buf.neck[:, 2] += level * smooth_noise(t, rng, 0.07, np.deg2rad(3.0))
    for side in (0, 1):
        sway = level * smooth_noise(t, rng, 0.15, np.deg2rad(1.5))
        swing_arm(buf, side, sway)
