"""How one action kind is timed and drawn, and the context the synthesiser hands to it."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.gait import StepWindow

Moves = tuple[float, float, float]  # (x, y, heading change) [m, m, rad] in the frame of the action's start


def _keep(action: Action, duration: float) -> Action:
    return replace(action, end=action.start + duration)


def _stays(action: Action) -> Moves:
    return 0.0, 0.0, 0.0


@dataclass(frozen=True)
class Behaviour:
    """How one action kind is timed and synthesised."""

    natural: Callable[[Action], float]  # natural duration [s] for the action's parameters
    apply: Callable[[Action, PoseBuffer, Context], None]  # writes the action into the buffer
    resolve: Callable[[Action, float], Action] = _keep  # fills defaults for a window of that duration
    flexible: Callable[[Action], bool] = lambda action: False  # may repeat/extend to fill time
    min_duration: float = 0.4  # [s]
    moves: Callable[[Action], Moves] = _stays  # where the body ends up, at the action's natural parameters


@dataclass
class Context:
    """Shared state of one synthesis: the whole timeline, the seed, the step windows so far."""

    actions: tuple[Action, ...]
    seed: int
    travelling: frozenset[str] = frozenset()  # the kinds that move the feet over the floor
    windows: list[StepWindow] = field(default_factory=list)

    def rng(self, action: Action) -> np.random.Generator:
        """A generator that depends only on the seed and the action's place on the timeline."""
        index = self.actions.index(action) if action in self.actions else len(self.actions)
        return np.random.default_rng([abs(int(self.seed)), index, 7919])

    def next_locomotion_start(self, action: Action) -> float | None:
        """[s] start of the next action after ``action`` that moves the feet, if any."""
        later = [a.start for a in self.actions if a.kind in self.travelling and a.start > action.start]
        return min(later) if later else None

    def jitter(self, action: Action, spread: float = 0.06) -> float:
        """A size factor near 1 that varies with the seed (natural variation between takes)."""
        return float(np.clip(1.0 + spread * self.rng(action).standard_normal(), 1 - 2 * spread, 1 + 2 * spread))
