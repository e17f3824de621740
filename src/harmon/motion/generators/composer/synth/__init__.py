"""The synthesiser: a timed motion plan to joint trajectories on the 22-joint skeleton.

Families are applied in layers: travel (root path and steps), the gait rhythm, whole-body and leg
actions, idle life, arm actions, head cues; then the channels are composed by forward kinematics.
"""

from __future__ import annotations

import numpy as np

from harmon.motion.generators.composer.body import Body
from harmon.motion.generators.composer.plan import MotionPlan
from harmon.motion.generators.composer.synth import (
    activities,
    dance,
    gestures,
    held_poses,
    jump,
    legs,
    locomotion,
    perturb,
    strikes,
    whole_body,
)
from harmon.motion.generators.composer.synth import head as head_cues
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.compose import compose
from harmon.motion.generators.composer.synth.gait import apply_rhythm
from harmon.motion.generators.composer.synth.idle import add_idle

LAYERS: tuple[dict[str, Behaviour], ...] = (
    {**locomotion.BEHAVIOURS, **jump.BEHAVIOURS, **perturb.BEHAVIOURS, **dance.BEHAVIOURS},
    {**whole_body.BEHAVIOURS, **legs.BEHAVIOURS},
    {**gestures.BEHAVIOURS, **strikes.BEHAVIOURS, **held_poses.BEHAVIOURS, **activities.BEHAVIOURS},
)
BEHAVIOURS: dict[str, Behaviour] = {kind: b for layer in LAYERS for kind, b in layer.items()}


def synthesize(plan: MotionPlan, fps: float = 30.0, seed: int = 0, body: Body | None = None) -> np.ndarray:
    """(T, 22, 3) [m] joint positions of ``plan`` at ``fps``; the same seed gives the same motion."""
    body = body or Body()
    n = int(round(plan.duration * fps)) + 1
    buf = PoseBuffer.rest(body, n, fps)
    ctx = Context(actions=plan.actions, seed=seed)
    ordered = sorted(plan.actions, key=lambda a: (a.start, a.track))
    for index, layer in enumerate(LAYERS):
        for action in ordered:
            if action.kind in layer:
                layer[action.kind].apply(action, buf, ctx)
        if index == 0:
            apply_rhythm(buf, ctx.windows, np.random.default_rng([abs(int(seed)), 1]))
        if index == 1:
            calm = any(a.kind == "stand" for a in plan.actions)
            add_idle(buf, np.random.default_rng([abs(int(seed)), 2]), 0.6 if calm else 1.0)
    for cue in plan.head:
        head_cues.apply(cue, buf)
    return compose(buf)


__all__ = ["BEHAVIOURS", "synthesize"]
