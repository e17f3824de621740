"""The synthesiser: a timed motion plan to joint trajectories on the 22-joint skeleton.

Families are applied in layers: travel (root path and steps), the gait rhythm, whole-body and leg
actions, idle life, arm actions, head cues; then the channels are composed by forward kinematics.
Each action is drawn by its kind's behaviour (``kinds/``).
"""

from __future__ import annotations

import numpy as np

from harmon.motion.generators.composer.body import Body
from harmon.motion.generators.composer.kinds import KINDS, behaviour, head_behaviour, kind_of
from harmon.motion.generators.composer.plan import MotionPlan
from harmon.motion.generators.composer.synth.behaviour import Context
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.compose import compose
from harmon.motion.generators.composer.synth.gait import apply_rhythm
from harmon.motion.generators.composer.synth.idle import add_idle

LAYERS: tuple[frozenset[str], ...] = (
    frozenset({"travel"}),  # the root path and the steps; then the gait's rhythm
    frozenset({"legs", "body"}),  # over planted feet; then the idle motion
    frozenset({"arms"}),
)
TRAVELLING = frozenset(name for name, kind in KINDS.items() if kind.family == "travel")
CALM_IDLE = 0.6  # idle motion level while someone stands still on purpose


def synthesize(plan: MotionPlan, fps: float = 30.0, seed: int = 0, body: Body | None = None) -> np.ndarray:
    """(T, 22, 3) [m] joint positions of ``plan`` at ``fps``; the same seed gives the same motion."""
    body = body or Body()
    n = int(round(plan.duration * fps)) + 1
    buf = PoseBuffer.rest(body, n, fps)
    ctx = Context(actions=plan.actions, seed=seed, travelling=TRAVELLING)
    ordered = sorted(plan.actions, key=lambda a: (a.start, a.track))
    for index, families in enumerate(LAYERS):
        for action in ordered:
            if kind_of(action.kind).family in families:
                behaviour(action).apply(action, buf, ctx)
        if index == 0:
            apply_rhythm(buf, ctx.windows, np.random.default_rng([abs(int(seed)), 1]))
        if index == 1:
            calm = any(kind_of(a.kind).calm for a in plan.actions)
            add_idle(buf, np.random.default_rng([abs(int(seed)), 2]), CALM_IDLE if calm else 1.0)
    for cue in plan.head:
        head_behaviour(cue).apply(cue, buf)
    return compose(buf)
