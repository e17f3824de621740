"""The built-in motion composer: language -> typed motion plan -> 22-joint human motion."""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.lazy import lazy_exports

if TYPE_CHECKING:
    from harmon.motion.generators.composer.generator import ComposerGenerator, plan_motion
    from harmon.motion.generators.composer.plan import Action, HandCue, HeadCue, MotionPlan

_EXPORTS = {
    "ComposerGenerator": "harmon.motion.generators.composer.generator",
    "plan_motion": "harmon.motion.generators.composer.generator",
    "Action": "harmon.motion.generators.composer.plan",
    "HandCue": "harmon.motion.generators.composer.plan",
    "HeadCue": "harmon.motion.generators.composer.plan",
    "MotionPlan": "harmon.motion.generators.composer.plan",
}
__getattr__ = lazy_exports(__name__, _EXPORTS)

__all__ = ["Action", "ComposerGenerator", "HandCue", "HeadCue", "MotionPlan", "plan_motion"]
