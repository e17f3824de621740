"""The parts of a robot spec (``spec.py``): sole, hands and fingers, arms, execution settings, ...

Each is a small frozen pydantic model refusing unknown keys; names that need the URDF to check
(joints, frames) are checked when the robot model is loaded.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, field_validator

SPEC_VERSION = 2
SIDES: tuple[str, ...] = ("left", "right")
GROUPS: tuple[str, ...] = ("legs", "waist", "head", "left_arm", "right_arm", "left_hand", "right_hand")
REQUIRED_GROUPS: tuple[str, ...] = ("legs", "left_arm", "right_arm")
# group roles, named once (``RobotSpec.body_joints`` and its siblings read them)
UPPER_BODY_GROUPS: tuple[str, ...] = ("waist", "head", "left_arm", "right_arm")  # above the legs, hands excluded
BODY_GROUPS: tuple[str, ...] = ("legs", *UPPER_BODY_GROUPS)  # every group but the hands (the IK solves these)
ARM_GROUPS: tuple[str, ...] = ("left_arm", "right_arm")
HAND_GROUPS: tuple[str, ...] = ("left_hand", "right_hand")
FINGER_ROLES: tuple[str, ...] = ("thumb", "index", "middle", "ring", "pinky")
KEYPOINTS: tuple[str, ...] = (
    "pelvis",
    "torso",
    "head",
    "left_hand",
    "right_hand",
    "left_shoulder",
    "right_shoulder",
    "left_elbow",
    "right_elbow",
    "left_foot",
    "right_foot",
)
# SMPL joints with a robot frame: shape fitting and the IK's position and orientation targets
RETARGET_JOINTS: tuple[str, ...] = (
    "pelvis",
    "l_hip",
    "r_hip",
    "l_knee",
    "r_knee",
    "l_ankle",
    "r_ankle",
    "spine3",
    "head",
    "l_shoulder",
    "r_shoulder",
    "l_elbow",
    "r_elbow",
    "l_wrist",
    "r_wrist",
)
HEAD_CUES: tuple[str, ...] = ("head", "waist", "none")

Name = Annotated[str, Field(min_length=1)]


def known_keys(value: dict[str, Any], valid: tuple[str, ...], what: str) -> dict[str, Any]:
    """``value`` itself when each key is one of ``valid``, else a ValueError naming the first other."""
    unknown = [k for k in value if k not in valid]
    if unknown:
        raise ValueError(f"unknown {what} {unknown[0]!r}; valid: {', '.join(valid)}")
    return value


def exact_keys(value: dict[str, Any], names: tuple[str, ...], what: str) -> dict[str, Any]:
    """``value`` itself when its keys are exactly ``names``, else a ValueError naming the missing."""
    missing = [k for k in names if k not in value]
    if missing:
        raise ValueError(f"missing {what}(s) {', '.join(missing)}")
    return known_keys(value, names, what)


class _Part(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Sole(_Part):
    """The sole as a rectangle in the foot frame (the foot keypoint's frame)."""

    offset: float  # [m] foot frame height above the sole
    half_length: PositiveFloat  # [m] along the foot's x
    half_width: PositiveFloat  # [m] along the foot's y
    center_x: float = 0.0  # [m] sole centre ahead of the foot frame
    center_y: float = 0.0  # [m] sole centre to the foot frame's left

    def corners(self) -> np.ndarray:
        """(4, 3) [m] the sole's corners in the foot frame."""
        return np.array(
            [
                [self.center_x + dx * self.half_length, self.center_y + dy * self.half_width, -self.offset]
                for dx in (-1.0, 1.0)
                for dy in (-1.0, 1.0)
            ]
        )


class FingerJoint(_Part):
    """One actuated joint of a finger: ``close`` is the sign of the rotation that curls the finger,
    ``curl`` the range [rad] of ``close * angle`` from open to fully curled."""

    joint: Name
    close: Literal[-1, 1]
    curl: tuple[float, float]

    @field_validator("curl")
    @classmethod
    def _ordered(cls, value: tuple[float, float]) -> tuple[float, float]:
        if not all(math.isfinite(v) for v in value) or value[1] <= value[0]:
            raise ValueError(f"must be [open, closed] with open < closed [rad], got {list(value)}")
        return value

    def angle(self, fraction: float) -> float:
        """[rad] the joint angle that curls the finger by ``fraction`` (0 open ... 1 fully curled)."""
        return self.close * (self.curl[0] + fraction * (self.curl[1] - self.curl[0]))

    def fraction(self, angle: Any) -> Any:
        """Curl (0 open ... 1 fully curled) of joint angle(s) ``angle`` [rad]."""
        return (self.close * angle - self.curl[0]) / (self.curl[1] - self.curl[0])


class ThumbRotation(_Part):
    """The joint that swings the thumb across the palm ("inward") or beside it ("outward")."""

    joint: Name
    inward: float  # [rad]
    outward: float = 0.0  # [rad]


class Hand(_Part):
    title: str = ""
    fingers: dict[str, tuple[FingerJoint, ...]]  # role (FINGER_ROLES) -> joints
    thumb_rotation: ThumbRotation | None = None

    @field_validator("fingers")
    @classmethod
    def _nonempty(cls, value: dict[str, tuple[FingerJoint, ...]]) -> dict[str, tuple[FingerJoint, ...]]:
        if not value:
            raise ValueError("a hand needs at least one finger")
        known_keys(value, FINGER_ROLES, "finger")
        for role, joints in value.items():
            if not joints:
                raise ValueError(f"finger {role} lists no joint")
        return value

    def joints(self) -> tuple[str, ...]:
        """Every joint the hand description names (thumb rotation first)."""
        out = [self.thumb_rotation.joint] if self.thumb_rotation else []
        return (*out, *(j.joint for role in FINGER_ROLES for j in self.fingers.get(role, ())))


class ExtraFrame(_Part):
    """A frame the URDF lacks, fixed to a link: e.g. a headless robot's head centre."""

    parent: Name  # link
    xyz: tuple[float, float, float]  # [m] origin in the parent link's frame


class Arm(_Part):
    shoulder_roll: Name  # the joint that swings the arm away from the body (self-collision avoidance)
    abduction: Literal[-1, 1]  # sign of ``shoulder_roll`` that lifts the arm outward
    wrist: tuple[Name, ...]  # wrist joints: no IK target of their own; lighter motors


class Arms(_Part):
    reach: PositiveFloat  # [m] what the offline judge lets a hand reach from its shoulder keypoint
    left: Arm
    right: Arm

    def side(self, side: str) -> Arm:
        return self.left if side == "left" else self.right


class JointSettings(_Part):
    """Execution settings of a joint or a group; unset values fall back to the next level."""

    acceleration: PositiveFloat | None = None  # [rad/s^2]
    kp: PositiveFloat | None = None  # [N m/rad] simulation PD stiffness
    armature: Annotated[float, Field(ge=0.0)] | None = None  # [kg m^2] reflected rotor inertia


class Walking(_Part):
    """What the walking pattern generator of ``harmon execute --sim`` may ask of the robot.

    Steps are measured from the support foot to the new foot, in the support foot's frame. Lengths
    left unset scale with the leg length ``L`` (hip roll joint to sole, standing straight; 0.90 m
    on the GR1, 0.69 m on the G1): see :data:`WALKING_PER_LEG` and :meth:`for_leg`.
    """

    step_length: PositiveFloat | None = None  # [m] longest step forward (0.15 L)
    step_back: PositiveFloat | None = None  # [m] longest step backward (0.13 L)
    step_width: PositiveFloat | None = None  # [m] widest sideways step beyond the feet spacing (0.11 L)
    step_yaw: PositiveFloat = 0.35  # [rad] largest turn of one step
    step_height: PositiveFloat | None = None  # [m] swing foot apex above the floor (0.055 L)
    single_support_s: PositiveFloat = 0.40  # [s] one foot on the floor
    double_support_s: Annotated[float, Field(ge=0.0)] = 0.10  # [s] both feet down between steps
    start_s: PositiveFloat = 0.8  # [s] double support before the first and after the last step
    feet_spacing: PositiveFloat | None = None  # [m] between the feet while walking; None: as standing
    knee_bend: PositiveFloat = 0.7  # [rad] knees of the walking height: the CoM of the robot with its
    # knees bent this much (hips and ankles half of it the other way) is the pendulum's height

    def for_leg(self, length: float) -> Walking:
        """These limits with every unset length filled in for a leg of ``length`` [m]."""
        filled = {k: share * length for k, share in WALKING_PER_LEG.items() if getattr(self, k) is None}
        return self.model_copy(update=filled)

    def length(self, key: str) -> float:
        """[m] a length of :meth:`for_leg`'s result (never None there)."""
        value = getattr(self, key)
        if value is None:
            raise ValueError(f"walking.{key} is unset; use Walking.for_leg first")
        return float(value)


# unset walking lengths as shares of the leg length
WALKING_PER_LEG = {"step_length": 0.15, "step_back": 0.13, "step_width": 0.11, "step_height": 0.055}


class WholeBody(_Part):
    """Gains and weights of the whole-body controller of ``harmon execute --sim`` (placo tasks).

    A task asks for ``kp * error + 2 sqrt(kp) * velocity error + feed-forward`` acceleration;
    weights rank the soft tasks against each other (the stance feet are hard constraints).
    """

    com_kp: PositiveFloat = 100.0  # [1/s^2] centre of mass
    com_weight: PositiveFloat = 30.0  # not more: the legs' posture must still count (docs/execute.md § 6.2)
    trunk_kp: PositiveFloat = 100.0  # [1/s^2] root link orientation
    trunk_weight: PositiveFloat = 1.0
    trunk_roll_weight: Annotated[float, Field(ge=0.0)] = 0.1  # root link roll back to level (walking)
    swing_kp: PositiveFloat = 400.0  # [1/s^2] a foot off the floor
    stance_kp: Annotated[float, Field(ge=0.0)] = 50.0  # [1/s^2] a standing foot's tilt back to flat
    stance_kd: Annotated[float, Field(ge=0.0)] = 50.0  # [1/s] a standing foot's slip braked (walking)
    swing_weight: PositiveFloat = 10.0
    joint_kp: PositiveFloat = 400.0  # [1/s^2] waist, head and arms following their targets
    joint_weight: PositiveFloat = 1.0
    joint_weight_walking: PositiveFloat = 0.1  # while walking: the walk's balance before the arms
    posture_kp: PositiveFloat = 100.0  # [1/s^2] legs toward their posture
    posture_weight: PositiveFloat = 1e-3  # while walking
    posture_weight_standing: PositiveFloat = 0.3  # standing: the motion's own leg joints
    friction: PositiveFloat = 0.8  # [-] friction coefficient the controller counts on
    tangential_weight: Annotated[float, Field(ge=0.0)] = 1e-5  # [1/N^2] cost of sideways contact forces
    support_margin: Annotated[float, Field(gt=0.0, le=1.0)] = 0.8  # [-] share of the sole the ZMP may use


class Execution(_Part):
    acceleration: PositiveFloat  # [rad/s^2] for joints their group and own settings leave open
    finger_velocity: PositiveFloat  # [rad/s] for joints whose URDF velocity limit is 0
    groups: dict[str, JointSettings] = Field(default_factory=dict)  # group (GROUPS) -> settings
    joints: dict[Name, JointSettings] = Field(default_factory=dict)
    walking: Walking = Walking()  # walking pattern generator limits (physics simulation)
    whole_body: WholeBody = WholeBody()  # whole-body controller gains (physics simulation)

    @field_validator("groups")
    @classmethod
    def _known(cls, value: dict[str, JointSettings]) -> dict[str, JointSettings]:
        return known_keys(value, GROUPS, "group")

    def setting(self, joint: str, group: str | None, key: str) -> float | None:
        """The joint's own ``key``, else its group's, else None."""
        own = getattr(self.joints.get(joint, JointSettings()), key)
        if own is not None or group is None:
            return own
        return getattr(self.groups.get(group, JointSettings()), key)


class Retarget(_Part):
    frames: dict[str, Name]  # SMPL joint -> robot frame
    t_pose: dict[Name, float] = Field(default_factory=dict)  # joint -> [rad]; others zero
    # the standing pose motions start from, joint -> [rad]; others zero (empty: the zero pose)
    stand_pose: dict[Name, float] = Field(default_factory=dict)

    @field_validator("frames")
    @classmethod
    def _all_joints(cls, value: dict[str, str]) -> dict[str, str]:
        return exact_keys(value, RETARGET_JOINTS, "SMPL joint")


class Editing(_Part):
    # who answers head cues: the head joints; the waist (a robot without a head turning its torso
    # instead); or nobody (reported "not possible on this robot")
    head_cues: Literal["head", "waist", "none"] = "head"


class Collisions(_Part):
    ignore: tuple[tuple[Name, Name], ...] = ()  # link pairs never checked for self-collision


class Expect(_Part):
    """What the registry test checks about a built-in robot (read from its own spec)."""

    movable_joints: int | None = None
    mimic_joints: int | None = None
    groups: dict[str, int] = Field(default_factory=dict)  # group -> joint count
    head_height: tuple[float, float] | None = None  # [m] head keypoint, standing straight


class Grx(_Part):
    joints: tuple[Name, ...]  # the GRx client's joint order as URDF joint names
    upper_start: int  # index of the first joint the upper-body control group streams


class Adapters(_Part):
    grx: Grx | None = None
