"""Options of the physics simulation that do not depend on the robot.

The robot's own numbers (step limits, controller gains) are in its spec: ``[execution.walking]``
and ``[execution.whole_body]`` (``harmon.robots.spec_parts.Walking`` / ``WholeBody``).
"""

from __future__ import annotations

from dataclasses import dataclass

from harmon.errors import InputError


@dataclass(frozen=True)
class Push:
    """An external force on the root link, to test balance: ``force`` [N] (world x, y, z) from
    ``start_s`` for ``duration_s`` [s] of execution time."""

    start_s: float
    duration_s: float
    force: tuple[float, float, float]

    def active(self, t: float) -> bool:
        return self.start_s <= t < self.start_s + self.duration_s


@dataclass(frozen=True)
class PhysicsConfig:
    """How ``harmon execute --sim`` runs the robot on its own feet."""

    timestep: float = 0.002
    """[s] MuJoCo step; the whole-body controller solves its QP once per step."""

    qdd_safe: float = 20.0
    """[rad/s^2] deceleration the controller keeps in hand to stop a joint before its limit."""

    fall_height_ratio: float = 0.5
    """[-] a pelvis lower than this share of its standing height is a fall."""

    fall_tilt_deg: float = 45.0
    """[deg] a torso tilted further from vertical is a fall."""

    after_fall_s: float = 0.5
    """[s] the simulation runs on this long after a fall, then stops."""

    finish_s: float = 12.0
    """[s] at most this long after the plan's end for a walk to place its last steps."""

    walk_piece_s: float = 30.0
    """[s] a longer walk segment is walked in pieces of at most this many seconds of commands, each
    planned on its own (the robot comes to rest between them)."""

    max_extra_steps: int = 24
    """Steps a walk may add after its commands end, to reach the commanded end pose."""

    contact_height: float = 0.025
    """[m] a motion's sole this close to the floor stands on it (the motion's contact schedule)."""

    min_phase_s: float = 0.25
    """[s] shortest contact or swing phase of a standing motion's schedule (shorter ones merge)."""

    com_support_share: float = 0.5
    """[-] share of the support polygon (scaled about its middle) the standing centre-of-mass
    reference may use; the rest is the margin that corrects disturbances."""

    balance_dt: float = 0.04
    """[s] pendulum step of the standing centre-of-mass plan."""

    balance_horizon_s: float = 4.0
    """[s] the standing centre-of-mass plan looks this far ahead; it is made again halfway."""

    liftoff_wait_s: float = 0.6
    """[s] longest a foot waits on the floor for the centre of mass to reach the other sole."""

    departure_com_cm: float = 3.0
    """[cm] a standing motion whose centre of mass the controller kept further than this from the
    motion's own (to stay balanced) is reported as a departure, not as "stood"."""

    departure_legs_deg: float = 10.0
    """[deg] likewise for the RMS gap between the simulated and the motion's leg joints."""

    pushes: tuple[Push, ...] = ()
    """External forces on the root link during the run (balance tests); none by default."""

    def __post_init__(self) -> None:
        if not 1e-4 <= self.timestep <= 0.01:
            raise InputError("timestep", f"must lie in [0.0001, 0.01] s, got {self.timestep}")
        if not 0.0 < self.fall_height_ratio < 1.0:
            raise InputError("fall_height_ratio", f"must lie in (0, 1), got {self.fall_height_ratio}")
        if not 0.0 < self.fall_tilt_deg < 90.0:
            raise InputError("fall_tilt_deg", f"must lie in (0, 90) deg, got {self.fall_tilt_deg}")
        if self.max_extra_steps < 0:
            raise InputError("max_extra_steps", f"must be >= 0, got {self.max_extra_steps}")
