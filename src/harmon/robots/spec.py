"""Robot spec, version 2: everything Harmon needs to know about a robot besides its URDF.

A spec is a TOML file validated by :class:`RobotSpec` and its parts (``spec_parts.py``; unknown
keys are refused, so a misspelt field is an error, not a silent default). What the file cannot
know without the URDF (that a joint or frame exists) is checked when the model is loaded
(``robots/model.py``); both kinds of problem become a :class:`SpecError`: one line naming the
file, the field and the problem.

Optional parts: the ``waist``, ``head`` and hand groups may be empty or absent (a robot without a
head, or without hands); ``hands`` describes each hand as a set of fingers named by role, each a
list of actuated joints with the sign that closes it and its curl range.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import Field, ValidationError, field_validator, model_validator

from harmon.errors import InputError
from harmon.robots.spec_parts import (
    ARM_GROUPS,
    BODY_GROUPS,
    FINGER_ROLES,
    GROUPS,
    HAND_GROUPS,
    HEAD_CUES,
    KEYPOINTS,
    REQUIRED_GROUPS,
    RETARGET_JOINTS,
    SIDES,
    SPEC_VERSION,
    UPPER_BODY_GROUPS,
    Adapters,
    Arm,
    Arms,
    Collisions,
    Editing,
    Execution,
    Expect,
    ExtraFrame,
    FingerJoint,
    Hand,
    JointSettings,
    Name,
    Retarget,
    Sole,
    ThumbRotation,
    Walking,
    WholeBody,
    _Part,
    exact_keys,
    known_keys,
)

__all__ = [
    "ARM_GROUPS",
    "BODY_GROUPS",
    "FINGER_ROLES",
    "GROUPS",
    "HAND_GROUPS",
    "HEAD_CUES",
    "KEYPOINTS",
    "RETARGET_JOINTS",
    "SIDES",
    "SPEC_VERSION",
    "UPPER_BODY_GROUPS",
    "Arm",
    "FingerJoint",
    "Hand",
    "JointSettings",
    "RobotSpec",
    "SpecError",
    "ThumbRotation",
    "Walking",
    "WholeBody",
    "validate_spec",
]


class SpecError(InputError):
    """A robot spec cannot be used: ``source`` the file, ``field`` the dotted field, ``problem`` why."""

    def __init__(self, source: str, field: str, problem: str) -> None:
        self.field = field
        super().__init__(source, f"{field}: {problem}" if field else problem)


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
    frames: dict[Name, ExtraFrame] = Field(default_factory=dict)  # added to the URDF's frames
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
        return known_keys(value, GROUPS, "group")

    @field_validator("hands")
    @classmethod
    def _known_sides(cls, value: dict[str, Hand]) -> dict[str, Hand]:
        return known_keys(value, SIDES, "side")

    @field_validator("keypoints")
    @classmethod
    def _all_keypoints(cls, value: dict[str, str]) -> dict[str, str]:
        return exact_keys(value, KEYPOINTS, "keypoint")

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
    def stand_pose(self) -> dict[str, float]:
        return self.retarget.stand_pose

    @property
    def foot_frames(self) -> tuple[str, str]:
        return self.keypoints["left_foot"], self.keypoints["right_foot"]

    @property
    def has_head(self) -> bool:
        return bool(self.groups["head"])

    def joints_of(self, groups: Iterable[str]) -> tuple[str, ...]:
        """The joints of ``groups``, group after group in the spec's order within each."""
        return tuple(j for g in groups for j in self.groups[g])

    @property
    def body_joints(self) -> tuple[str, ...]:
        """Legs, waist, head and arms: every grouped joint but the fingers."""
        return self.joints_of(BODY_GROUPS)

    @property
    def upper_body_joints(self) -> tuple[str, ...]:
        """Waist, head and arms (no legs, no fingers)."""
        return self.joints_of(UPPER_BODY_GROUPS)

    @property
    def arm_joints(self) -> tuple[str, ...]:
        """Both arms, left first."""
        return self.joints_of(ARM_GROUPS)

    @property
    def hand_joints(self) -> tuple[str, ...]:
        """Both hands' actuated joints, left first."""
        return self.joints_of(HAND_GROUPS)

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
