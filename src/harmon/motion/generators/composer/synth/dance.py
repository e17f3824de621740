"""Dancing: a bounce on every beat, hips swaying, step-touches to the sides, grooving arms.

Styles: the default step-touch groove; "waltz" turns a full circle in a dance hold; "ballet"
rounds the arms overhead and turns.
"""

from __future__ import annotations

import numpy as np

from harmon.geometry import unit
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.arm_poses import mirror
from harmon.motion.generators.composer.synth.armkit import gesture, hold_keys, tempo
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import LEFT, RIGHT, PoseBuffer
from harmon.motion.generators.composer.synth.feet import FootMove
from harmon.motion.generators.composer.synth.gait import GAITS, StepWindow, take_steps
from harmon.motion.generators.composer.synth.timing import envelope, ramp

BEAT = 0.5  # [s]


def _apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    beat = BEAT * tempo(a)
    t = buf.t
    w = envelope(t, a.start, a.end, 0.5)
    ph = (t - a.start) / beat
    size = float(np.clip(a.scale, 0.5, 1.4))
    buf.pelvis_dz -= w * size * (0.025 + 0.025 * np.cos(2 * np.pi * ph))
    buf.pelvis_shift[:, 1] += w * size * 0.045 * np.sin(np.pi * ph)
    buf.spine[:, 0] -= w * size * np.deg2rad(5.0) * np.sin(np.pi * ph)
    buf.neck[:, 1] += w * np.deg2rad(5.0) * np.cos(2 * np.pi * ph)
    style = a.style or "groove"
    if style in ("waltz", "ballet"):
        _turning(a, buf, ctx, style)
        return
    n_beats = int((a.duration - 0.6) / beat)
    for k in range(0, n_beats - 1, 2):
        side = LEFT if (k // 2) % 2 == 0 else RIGHT
        plan = buf.feet[side]
        tb = a.start + 0.3 + k * beat
        here, yaw = plan.placement(tb)
        c, s = np.cos(yaw), np.sin(yaw)
        out = 0.2 * size * (1.0 if side == LEFT else -1.0)
        there = here + np.array([-s * out, c * out, 0.0])
        plan.add(FootMove(tb, tb + 0.7 * beat, here, there, yaw, yaw, lift=0.05))
        plan.add(FootMove(tb + beat, tb + 1.7 * beat, there, here, yaw, yaw, lift=0.05))
    rise = 0.5
    for side in (LEFT, RIGHT):
        upper = mirror(unit((0.15, 0.35, -1.0)), side)
        high = (upper, mirror(unit((0.85, 0.15, 0.5)), side))
        low = (upper, mirror(unit((0.9, 0.2, -0.05)), side))
        keys_ = []
        for k in range(n_beats + 1):
            up = (k % 2 == 0) ^ (side == RIGHT)
            keys_.append((a.start + rise + k * beat, high if up else low))
        gesture(buf, side, a.start, a.end, [kk for kk in keys_ if kk[0] < a.end - rise])


def _turning(a: Action, buf: PoseBuffer, ctx: Context, style: str) -> None:
    i0 = buf.frame(a.start)
    turns = 1.0 if a.duration < 6 else 2.0
    w = ramp(buf.t, a.start + 0.3, a.end - 0.4)
    buf.root_yaw[i0:] = buf.root_yaw[i0] + 2 * np.pi * turns * w[i0:]
    buf.root_xy[i0:] = buf.root_xy[i0]
    window = StepWindow(a.start, a.end - 0.3, GAITS["turn"], 1.2)
    take_steps(buf, window, LEFT, True)
    ctx.windows.append(window)
    for side in (LEFT, RIGHT):
        if style == "ballet":
            pose = (mirror(unit((0.3, 0.35, 0.9)), side), mirror(unit((0.35, -0.6, 0.7)), side))
        elif side == LEFT:
            pose = (mirror(unit((0.2, 0.9, 0.2)), side), mirror(unit((0.25, 0.15, 0.95)), side))
        else:
            pose = (mirror(unit((0.75, 0.6, -0.1)), side), mirror(unit((0.35, -0.9, 0.1)), side))
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, 0.6, 0.6))


DANCE = Behaviour(lambda a: 6.0, _apply, flexible=lambda a: True, min_duration=1.5)
