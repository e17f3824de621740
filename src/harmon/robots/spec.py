"""Robot spec, version 2: everything Harmon needs to know about a robot besides its URDF.

A spec is a TOML file validated by the pydantic models below (``extra`` keys are refused, so a
misspelt field is an error, not a silent default). What the file cannot know without the URDF
(that a joint or frame exists) is checked when the model is loaded (``robots/model.py``); both
kinds of problem become a :class:`SpecError`: one line naming the file, the field and the problem.

Optional parts: the ``waist``, ``head`` and hand groups may be empty or absent (a robot without a
head, or without hands); ``hands`` describes each hand as a set of fingers named by role, each a
list of actuated joints with the sign that closes it and its curl range.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, ValidationError, field_validator, model_validator

from harmon.errors import InputError

SPEC_VERSION = 2
SIDES: tuple[str, ...] = ("left", "right")
GROUPS: tuple[str, ...] = ("legs", "waist", "head", "left_arm", "right_arm", "left_hand", "right_hand")
REQUIRED_GROUPS: tuple[str, ...] = ("legs", "left_arm", "right_arm")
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


class SpecError(InputError):
    """A robot spec cannot be used: ``source`` the file, ``field`` the dotted field, ``problem`` why."""

    def __init__(self, source: str, field: str, problem: str) -> None:
        self.field = field
        super().__init__(source, f"{field}: {problem}" if field else problem)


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
        unknown = [r for r in value if r not in FINGER_ROLES]
        if unknown:
            raise ValueError(f"unknown finger {unknown[0]!r}; valid: {', '.join(FINGER_ROLES)}")
        for role, joints in value.items():
            if not joints:
                raise ValueError(f"finger {role} lists no joint")
        return value

    def joints(self) -> tuple[str, ...]:
        """Every joint the hand description names (thumb rotation first)."""
        out = [self.thumb_rotation.joint] if self.thumb_rotation else []
        return (*out, *(j.joint for role in FINGER_ROLES for j in self.fingers.get(role, ())))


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


class Execution(_Part):
    acceleration: PositiveFloat  # [rad/s^2] for joints their group and own settings leave open
    finger_velocity: PositiveFloat  # [rad/s] for joints whose URDF velocity limit is 0
    groups: dict[str, JointSettings] = Field(default_factory=dict)  # group (GROUPS) -> settings
    joints: dict[Name, JointSettings] = Field(default_factory=dict)

    @field_validator("groups")
    @classmethod
    def _known(cls, value: dict[str, JointSettings]) -> dict[str, JointSettings]:
        unknown = [g for g in value if g not in GROUPS]
        if unknown:
            raise ValueError(f"unknown group {unknown[0]!r}; valid: {', '.join(GROUPS)}")
        return value

    def setting(self, joint: str, group: str | None, key: str) -> float | None:
        """The joint's own ``key``, else its group's, else None."""
        own = getattr(self.joints.get(joint, JointSettings()), key)
        if own is not None or group is None:
            return own
        return getattr(self.groups.get(group, JointSettings()), key)


class Retarget(_Part):
    frames: dict[str, Name]  # SMPL joint -> robot frame
    t_pose: dict[Name, float] = Field(default_factory=dict)  # joint -> [rad]; others zero

    @field_validator("frames")
    @classmethod
    def _all_joints(cls, value: dict[str, str]) -> dict[str, str]:
        missing = [j for j in RETARGET_JOINTS if j not in value]
        extra = [j for j in value if j not in RETARGET_JOINTS]
        if missing:
            raise ValueError(f"missing SMPL joint(s) {', '.join(missing)}")
        if extra:
            raise ValueError(f"unknown SMPL joint(s) {', '.join(extra)}; valid: {', '.join(RETARGET_JOINTS)}")
        return value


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


class RobotSpec(_Part):
    """A robot: its URDF, joint groups, hands, keypoint frames, retargeting frames, T pose, soles,
    execution settings. ``spec_file`` is set by the loader."""

    version: Literal[2]
    name: Annotated[str, Field(pattern=r"^[a-z0-9][a-z0-9_.-]*$")]
    title: str = ""
    description: str | None = None  # URDF stem in fourier-robot-descriptions
    urdf: str | None = None  # URDF path, relative to the spec file
    package_dirs: tuple[str, ...] = ()  # folders holding the packages of package:// URIs, relative to the spec
    root_frame: Name
    sole: Sole
    groups: dict[str, tuple[Name, ...]]  # every name of GROUPS, empty when the robot lacks it
    arms: Arms
    hands: dict[str, Hand] = Field(default_factory=dict)  # "left" / "right"
    keypoints: dict[str, Name]
    retarget: Retarget
    execution: Execution
    editing: Editing = Editing()
    collisions: Collisions = Collisions()
    expect: Expect = Expect()
    adapters: Adapters = Adapters()
    spec_file: Path | None = None

    @field_validator("groups", mode="before")
    @classmethod
    def _fill_groups(cls, value: Any) -> Any:
        if isinstance(value, dict):
            return {g: value.get(g, ()) for g in GROUPS} | {k: v for k, v in value.items() if k not in GROUPS}
        return value

    @field_validator("groups")
    @classmethod
    def _known_groups(cls, value: dict[str, tuple[str, ...]]) -> dict[str, tuple[str, ...]]:
        unknown = [g for g in value if g not in GROUPS]
        if unknown:
            raise ValueError(f"unknown group {unknown[0]!r}; valid: {', '.join(GROUPS)}")
        return value

    @field_validator("hands")
    @classmethod
    def _known_sides(cls, value: dict[str, Hand]) -> dict[str, Hand]:
        unknown = [s for s in value if s not in SIDES]
        if unknown:
            raise ValueError(f"unknown side {unknown[0]!r}; valid: left, right")
        return value

    @field_validator("keypoints")
    @classmethod
    def _all_keypoints(cls, value: dict[str, str]) -> dict[str, str]:
        missing = [k for k in KEYPOINTS if k not in value]
        extra = [k for k in value if k not in KEYPOINTS]
        if missing:
            raise ValueError(f"missing keypoint(s) {', '.join(missing)}")
        if extra:
            raise ValueError(f"unknown keypoint(s) {', '.join(extra)}; valid: {', '.join(KEYPOINTS)}")
        return value

    @model_validator(mode="after")
    def _consistent(self) -> RobotSpec:
        if (self.description is None) == (self.urdf is None):
            raise ValueError("give exactly one of 'urdf' (a path) or 'description' (a fourier-robot-descriptions URDF)")
        for group in REQUIRED_GROUPS:
            if not self.groups[group]:
                raise ValueError(f"groups.{group} is empty; Harmon needs legs and two arms")
        seen: dict[str, str] = {}
        for group, joints in self.groups.items():
            for joint in joints:
                if joint in seen:
                    raise ValueError(f"joint {joint!r} is in groups.{seen[joint]} and groups.{group}")
                seen[joint] = group
        for side, hand in self.hands.items():
            outside = [j for j in hand.joints() if seen.get(j) != f"{side}_hand"]
            if outside:
                raise ValueError(f"hands.{side} names {outside[0]!r}, which is not in groups.{side}_hand")
        for side in SIDES:
            arm = self.arms.side(side)
            for joint in (arm.shoulder_roll, *arm.wrist):
                if seen.get(joint) != f"{side}_arm":
                    raise ValueError(f"arms.{side} names {joint!r}, which is not in groups.{side}_arm")
        return self

    # ---- accessors the stages read ---------------------------------------------------------
    @property
    def sole_offset(self) -> float:
        return self.sole.offset

    @property
    def sole_half_length(self) -> float:
        return self.sole.half_length

    @property
    def sole_half_width(self) -> float:
        return self.sole.half_width

    @property
    def sole_center_x(self) -> float:
        return self.sole.center_x

    @property
    def sole_center_y(self) -> float:
        return self.sole.center_y

    @property
    def default_finger_velocity(self) -> float:
        return self.execution.finger_velocity

    @property
    def default_acceleration(self) -> float:
        return self.execution.acceleration

    @property
    def retarget_frames(self) -> dict[str, str]:
        return self.retarget.frames

    @property
    def t_pose(self) -> dict[str, float]:
        return self.retarget.t_pose

    @property
    def foot_frames(self) -> tuple[str, str]:
        return self.keypoints["left_foot"], self.keypoints["right_foot"]

    @property
    def has_head(self) -> bool:
        return bool(self.groups["head"])

    def group_of(self, joint: str) -> str | None:
        return next((g for g, joints in self.groups.items() if joint in joints), None)

    def finger(self, side: str, role: str) -> tuple[FingerJoint, ...]:
        """The joints of finger ``role`` on ``side`` (empty when that hand has no such finger)."""
        hand = self.hands.get(side)
        return hand.fingers.get(role, ()) if hand is not None else ()

    def finger_roles(self, side: str) -> tuple[str, ...]:
        hand = self.hands.get(side)
        return tuple(r for r in FINGER_ROLES if hand is not None and r in hand.fingers)

    @property
    def label(self) -> str:
        """Where the spec comes from, for messages: its file, or its name."""
        return str(self.spec_file) if self.spec_file is not None else self.name


def _field(loc: tuple[int | str, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def validate_spec(raw: dict[str, Any], source: Path) -> RobotSpec:
    """The spec of a parsed TOML document, or a :class:`SpecError` naming ``source`` and the field."""
    try:
        spec = RobotSpec.model_validate({**raw, "spec_file": source})
    except ValidationError as exc:
        first = exc.errors()[0]
        loc = tuple(p for p in first["loc"] if p not in ("function-after", "function-before"))
        message = first["msg"].removeprefix("Value error, ")
        if first["type"] == "missing":
            message = "missing (required)"
        elif first["type"] == "extra_forbidden":
            message = "unknown field (misspelt?)"
        elif first["type"] == "literal_error" and loc == ("version",):
            message = f"this Harmon reads spec version {SPEC_VERSION}, got {first.get('input')!r}"
        more = exc.error_count() - 1
        raise SpecError(
            str(source), _field(loc), message + (f" (and {more} more problem(s))" if more else "")
        ) from None
    return spec
