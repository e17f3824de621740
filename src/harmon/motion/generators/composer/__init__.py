"""The built-in motion composer: language -> typed motion plan -> 22-joint human motion."""

from harmon.motion.generators.composer.generator import ComposerGenerator, plan_motion
from harmon.motion.generators.composer.plan import Action, HandCue, HeadCue, MotionPlan

__all__ = ["Action", "ComposerGenerator", "HandCue", "HeadCue", "MotionPlan", "plan_motion"]
