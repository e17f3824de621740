"""Every constant of the IK in one typed value, recorded in ``report.json``.

Costs follow pink's convention: a task's residual is its error times its cost, and the QP minimises
half the sum of squared residuals, so a position cost of 1.0 [cost]/[m] weighs a 1 cm error like an
orientation cost of 1.0 [cost]/[rad] weighs 0.01 rad.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from types import MappingProxyType
from typing import Any

# IK tasks: SMPL joint -> position cost [cost]/[m]
POSITION_COSTS: MappingProxyType[str, float] = MappingProxyType(
    {
        "pelvis": 1.0,
        "l_shoulder": 0.5,
        "r_shoulder": 0.5,
        "l_elbow": 0.8,
        "r_elbow": 0.8,
        "l_wrist": 1.0,
        "r_wrist": 1.0,
        "l_knee": 1.5,  # knees decide thigh and shank directions: followed closely
        "r_knee": 1.5,
        "l_ankle": 2.0,
        "r_ankle": 2.0,
    }
)
# IK tasks: SMPL joint -> orientation cost [cost]/[rad]; the ankles' applies only while the sole is kept level
ORIENTATION_COSTS: MappingProxyType[str, float] = MappingProxyType(
    {"pelvis": 1.0, "spine3": 0.5, "head": 0.2, "l_ankle": 0.3, "r_ankle": 0.3}
)


@dataclass(frozen=True)
class IkConfig:
    """Costs, limits and iteration rules of the retargeting IK."""

    position_costs: dict[str, float] = field(default_factory=lambda: dict(POSITION_COSTS))  # [cost]/[m]
    orientation_costs: dict[str, float] = field(default_factory=lambda: dict(ORIENTATION_COSTS))  # [cost]/[rad]
    posture_cost: float = 1e-2  # [cost]/[rad] pull of every body joint towards zero
    # [cost]/[rad] wrists have no target; near a straight elbow their yaw shares an axis with the
    # shoulder's and would otherwise spin freely
    wrist_posture_cost: float = 0.3
    catch_up_cost: float = 1.0  # [cost]/[rad] pull towards the ideal configuration where the robot is too slow
    step_cost: float = 0.03  # [cost]/[rad] on every body joint's step: keeps joints the tasks barely see still
    lm_damping: float = 1e-6  # Levenberg-Marquardt damping, times the squared residual [cost]^2
    damping: float = 1e-12  # Tikhonov damping on every tangent coordinate
    solver: str = "daqp"
    warmup_iterations: int = 60  # at most, at frame 0, from the standing pose
    warmup_step: float = 3e-3  # [rad] or [m]: the warm-up stops once no coordinate moves more
    max_iterations: int = 3  # per later frame; the first alone usually suffices
    tolerance: float = 0.02  # [m] a frame stops iterating once the convergence frames are this close
    convergence_tasks: tuple[str, ...] = ("pelvis", "l_wrist", "r_wrist", "l_ankle", "r_ankle")
    progress: float = 0.7  # stop iterating when an iteration removes less than 30 % of the remaining error
    rejoin_tolerance: float = 1e-3  # [rad] or [m]: a partial re-solve has rejoined the earlier solution
    configuration_gain: float = 0.5  # share of the distance to a joint limit one step may close
    speed_margin: float = 0.99  # share of the URDF velocity limit the IK may use
    floor_gain: float = 0.5  # share of the distance to the floor one step may close
    swing_passes: int = 4  # extra partial passes lifting swinging feet that dig into the floor
    swing_tolerance: float = 0.005  # [m] a swinging sole may sink this much before it is lifted

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    @property
    def task_names(self) -> tuple[str, ...]:
        """SMPL joints with a position or orientation task, position tasks first."""
        extra = [n for n in self.orientation_costs if n not in self.position_costs]
        return (*self.position_costs, *extra)


__all__ = ["ORIENTATION_COSTS", "POSITION_COSTS", "IkConfig"]
