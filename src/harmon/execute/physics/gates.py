"""From scheduled contacts to the controller's, with what the simulated robot measures.

- Lift-off (standing motions): a foot scheduled to lift stays down until the measured centre of
  mass is over the other foot's ``zmp`` region (``LIFTOFF_TOL`` outside it at most), or until it
  has waited ``liftoff_wait_s``; the wait is recorded (the motion's timing departs by it). Then,
  if standing still on the other foot needs more torque than a motor has
  (:func:`~harmon.execute.physics.single_support.single_support_load` above 1), the foot does not
  lift at all until the motion puts it down again: the robot stays up, the refusal is recorded.
- Landing: a swinging foot scheduled to land is counted as standing only once its sole is within
  ``LANDED_M`` of the floor; until then (at most ``LANDING_WAIT_S``) it keeps descending.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.physics.control_model import ControlModel
from harmon.execute.physics.single_support import Load, single_support_load

LIFTOFF_TOL = 0.01  # [m]
LANDED_M = 0.005  # [m]
LANDING_WAIT_S = 0.15  # [s]


@dataclass
class ContactGate:
    control: ControlModel
    config: PhysicsConfig
    standing: dict[str, bool] = field(default_factory=lambda: {"left": True, "right": True})
    since: dict[str, float | None] = field(default_factory=lambda: {"left": None, "right": None})
    liftoff_delays: list[float] = field(default_factory=list)  # [s] how long each lift-off waited
    refused: list[tuple[float, Load]] = field(default_factory=list)  # (time [s], load) of lift-offs not made
    _holding: dict[str, bool] = field(default_factory=lambda: {"left": False, "right": False})

    def decide(
        self, side: str, scheduled: bool, t: float, sole_height: float, com: np.ndarray, other_foot: np.ndarray | None
    ) -> tuple[bool, bool]:
        """(standing, descending) for foot ``side`` at time ``t``.

        ``other_foot``: (4, 4) frame of the other foot when a lift-off must wait for the centre of
        mass (standing motions), None to lift on schedule (the walking pattern generator's timing).
        """
        now = self.standing[side]
        if scheduled:
            self._holding[side] = False
        if now and not scheduled:
            return self._lift(side, t, com, other_foot), False
        if not now and scheduled and sole_height > LANDED_M and self._waited(side, t) < LANDING_WAIT_S:
            return False, True
        self.since[side] = None
        self.standing[side] = scheduled
        return scheduled, False

    def _lift(self, side: str, t: float, com: np.ndarray, other_foot: np.ndarray | None) -> bool:
        """Whether foot ``side``, scheduled to lift, still stands."""
        if self._holding[side]:
            return True
        other = "right" if side == "left" else "left"
        if other_foot is not None:
            if not self._over(other_foot, com, other) and self._waited(side, t) < self.config.liftoff_wait_s:
                return True
            load = single_support_load(self.control, other)
            if load.ratio > 1.0:
                self.refused.append((t, load))
                self._holding[side] = True
                self.since[side] = None
                return True
        start = self.since[side]
        if start is not None:
            self.liftoff_delays.append(t - start)
        self.since[side] = None
        self.standing[side] = False
        return False

    def _waited(self, side: str, t: float) -> float:
        """[s] since the current wait of foot ``side`` began (it begins now if none runs)."""
        start = self.since[side]
        if start is None:
            self.since[side] = start = t
        return t - start

    def _over(self, foot: np.ndarray, com: np.ndarray, side: str) -> bool:
        rect = self.control.supports[side].zmp
        local = np.linalg.inv(foot) @ np.array([com[0], com[1], foot[2, 3], 1.0])
        return bool(
            abs(local[0]) <= 0.5 * rect.length + LIFTOFF_TOL and abs(local[1]) <= 0.5 * rect.width + LIFTOFF_TOL
        )
