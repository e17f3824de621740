"""Every constant of retargeting in one typed value, recorded in ``report.json`` (``retarget.ik_config``).

Costs follow pink's convention: a task's residual is its error times its cost, and the QP minimises
half the sum of squared residuals, so a position cost of 1.0 [cost]/[m] weighs a 1 cm error like an
orientation cost of 1.0 [cost]/[rad] weighs 0.01 rad.

Besides the QP (costs, limits, iteration rules) the config holds the rules that turn a human motion
into targets (contacts, planted soles, swing clearance, grounding a floating body, raised arms) and
those that put the solved motion on the floor, so that a motion can be retargeted again exactly as
it was from its report alone (``IkConfig.from_dict``).
"""

from __future__ import annotations

import dataclasses
from dataclasses import asdict, dataclass, field
from types import MappingProxyType
from typing import Any

from harmon.errors import InputError, UnknownNameError
from harmon.thresholds import threshold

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
    """Costs, limits and iteration rules of the retargeting IK, and the rules that build its targets."""

    # ---- tasks -----------------------------------------------------------------------------
    position_costs: dict[str, float] = field(default_factory=lambda: dict(POSITION_COSTS))
    """[cost]/[m] SMPL joint -> cost of its frame's position task."""
    orientation_costs: dict[str, float] = field(default_factory=lambda: dict(ORIENTATION_COSTS))
    """[cost]/[rad] SMPL joint -> cost of its frame's orientation task."""
    posture_cost: float = 1e-2
    """[cost]/[rad] pull of every body joint towards zero."""
    wrist_posture_cost: float = 0.3
    """[cost]/[rad] pull of the wrist joints towards zero: they have no target, and near a straight
    elbow their yaw shares an axis with the shoulder's and would otherwise spin freely."""
    catch_up_cost: float = 1.0
    """[cost]/[rad] pull towards the ideal configuration where the robot is too slow for the human."""
    step_cost: float = 0.03
    """[cost]/[rad] on every body joint's step: keeps joints the tasks barely see still."""
    lm_damping: float = 1e-6
    """Levenberg-Marquardt damping of the frame tasks, times their squared residual [cost]^2."""
    damping: float = 1e-12
    """Tikhonov damping on every tangent coordinate."""
    # ---- solver ----------------------------------------------------------------------------
    solver: str = "daqp"
    """QP backend: daqp (built in, called directly), or any backend qpsolvers finds installed."""
    warmup_iterations: int = 200
    """Most QP steps at frame 0, converging from the standing pose."""
    warmup_step: float = 3e-3
    """[rad] or [m]: the warm-up stops once no coordinate moves more in one step."""
    warmup_max_turn: float = 0.03
    """[rad] the largest body-joint turn of one warm-up step (longer steps are shortened). The
    self-collision limit sees the pairs within collision_detection and holds them to first order:
    with 0.1 rad steps from the standing pose Qinglong's forearm (60 cm of lever) still drifted
    0.7 cm into its hip, with unbounded ones the G1's hands went through its thighs."""
    max_iterations: int = 3
    """QP steps per later frame at most; the first alone usually suffices."""
    tolerance: float = 0.02
    """[m] a frame stops iterating once the convergence tasks are this close to their targets."""
    convergence_tasks: tuple[str, ...] = ("pelvis", "l_wrist", "r_wrist", "l_ankle", "r_ankle")
    """Position tasks whose error decides when a frame has converged."""
    progress: float = 0.7
    """A frame stops iterating when a step removes less than 1 - progress of the remaining error, or
    when what is left is mostly what the step chose to leave (the part of it the step's linear model
    did not foresee is under 1 - progress of it, about all another step could still remove)."""
    rejoin_tolerance: float = 1e-3
    """[rad] or [m]: a partial re-solve has rejoined the earlier solution."""
    # ---- limits ----------------------------------------------------------------------------
    configuration_gain: float = 0.5
    """Share of the distance to a joint limit one step may close."""
    speed_margin: float = 0.99
    """Share of the URDF velocity limit the IK may use."""
    speed_change: float | None = 0.45
    """Share of the URDF velocity limit by which a body joint's speed may change from one frame to the
    next (the acceleration limit; the check counts a change over half of it as a jolt); None: no limit."""
    speed_change_groups: tuple[str, ...] = ("waist", "head", "left_arm", "right_arm")
    """Joint groups the acceleration limit holds (the legs follow the human's steps: held to it, a
    foot that stops dead at its plant slides instead)."""
    floor_gain: float = 0.5
    """Share of the distance to the floor one step may close."""
    self_collision: bool = True
    """Keep the robot's links apart (the self-collision limit, from the URDF's collision geometry)."""
    collision_distance: float = 0.005
    """[m] least distance the self-collision limit keeps between two links (the check counts 5 mm of
    penetration, so linearisation errors stay below it)."""
    collision_detection: float = 0.05
    """[m] link pairs closer than this enter the QP."""
    collision_gain: float = 0.5
    """Share of the distance above collision_distance one step may close."""
    collision_parts: tuple[str, ...] = ("left_arm", "right_arm", "left_hand", "right_hand", "head", "pelvis")
    """Body parts whose links the self-collision limit keeps off every other part (the pelvis: a deep
    squat's thighs stop short of it; the legs among themselves follow the human's own leg paths and
    planted soles)."""
    collision_reuse: float = 0.1
    """[rad] or [m]: the later steps of one chain of a frame carry the self-collision rows of its first
    step (their distances moved along them) while no body joint has moved more than this since."""
    collision_accuracy: float = 0.001
    """[m] what coal said about a pair of links is carried over later steps and frames (the distance
    moved along its row) until it may be off by more than this (from how far each joint between the
    links has turned and how far it lies from them), or by more than the pair's distance above
    collision_detection."""
    separation_distance: float = 0.005
    """[m] where the upper body is solved again on legs the dynamics filter re-planned
    (``solve_upper_body(separate=True)``: a thigh can move into a hand), link pairs closer than this
    are pulled back out to it ..."""
    separation_cost: float = 10.0
    """[cost]/[m] ... with this cost (a wrist's position task has 1)."""
    # ---- targets: contacts and feet (``footing``, ``targets``) -------------------------------
    stance_speed: float = 0.3
    """[m/s] horizontal ankle speed below which a human foot may be in contact."""
    stance_height: float = 0.04
    """[m] ankle height above its floor level below which a human foot may be in contact."""
    stance_floor_percentile: float = 5.0
    """[%] percentile of an ankle's heights taken as its floor level."""
    approach_height: float = 0.02
    """[m] a swinging ankle lower than this above its plant is drawn towards the plant."""
    approach_time: float = 0.1
    """[s] a swinging ankle whose first frame off its plant (or last before it) would move the sole
    faster than approach_speed (a human foot that rises and moves at once, as in a quick turning
    step) is also drawn towards the plant over this much after lift-off and before touch-down, so
    the sole leaves and reaches it from rest (0: by its height alone)."""
    approach_speed: float = 0.9
    """[m/s] see approach_time; walking steps leave their plants slower and keep their own paths."""
    swing_clearance: float = 0.02
    """[m] least height of a swinging sole once its ankle is approach_height up or more."""
    level_sole_height: float = 0.03
    """[m] a sole this close to its lowest height is kept level even while it moves."""
    # ---- targets: a floating body (``grounding``) ------------------------------------------
    airborne_height: float = 0.02
    """[m] both ankles this far above their standing height: the body is off the floor."""
    max_flight: float = field(default_factory=lambda: threshold("feet.flight_max_s").value)
    """[s] longest flight kept as it is (a jump's); a longer hover is lowered onto the floor. The
    threshold table's flight row, so that no flight kept fails a check."""
    flight_ramp: float = 0.2
    """[s] blending into and out of a lowered hover."""
    # ---- targets: raised arms (``arm_lift``) -----------------------------------------------
    arm_lift: bool = True
    """Raised arms keep their height relative to the head (a hand above a human head stays above the robot's)."""
    arm_reach_share: float = 0.995
    """Share of the arm's length a lifted wrist may rise above its shoulder."""
    # ---- the floor after solving (``placement``, ``floor``) --------------------------------
    swing_passes: int = 4
    """Extra partial passes lifting swinging feet that dig into the floor."""
    swing_tolerance: float = 0.005
    """[m] a swinging sole may sink this much before it is lifted."""
    lift_window: float = 0.2
    """[s] a lifted swinging foot rises over this window around the frames where it would sink."""
    lift_margin: float = 0.003
    """[m] a lifted swinging foot clears the floor by this much more than it sank."""
    contact_smoothing: float = 0.1
    """[s] window of the moving average on the height the motion is lowered by to meet the floor."""

    def __post_init__(self) -> None:
        from harmon.retarget.qp import BUILT_IN, available_solvers

        if self.solver != BUILT_IN and self.solver not in available_solvers():
            raise UnknownNameError("QP solver", self.solver, available_solvers())

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> IkConfig:
        """The config a report recorded (``as_dict``'s output, read back from JSON); missing keys keep
        their defaults, an unknown key is refused."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise UnknownNameError("IK config field", unknown[0], names)
        values = dict(data)
        for key in ("convergence_tasks", "collision_parts", "speed_change_groups"):
            if key in values:
                values[key] = tuple(values[key])
        for key in ("position_costs", "orientation_costs"):
            if key in values and not isinstance(values[key], dict):
                raise InputError(f"ik_config.{key}", "must map SMPL joints to costs")
        return cls(**values)

    @property
    def task_names(self) -> tuple[str, ...]:
        """SMPL joints with a position or orientation task, position tasks first."""
        extra = [n for n in self.orientation_costs if n not in self.position_costs]
        return (*self.position_costs, *extra)


__all__ = ["ORIENTATION_COSTS", "POSITION_COSTS", "IkConfig"]
