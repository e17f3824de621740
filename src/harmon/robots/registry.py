"""Robots as data: each robot is a TOML file in ``specs/``; this module reads them."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

from harmon.errors import UnknownNameError

SPEC_DIR = Path(__file__).parent / "specs"
GROUPS: tuple[str, ...] = ("legs", "waist", "head", "left_arm", "right_arm", "left_hand", "right_hand")
FINGERS: tuple[str, ...] = ("thumb", "index", "middle", "ring", "pinky")


@dataclass(frozen=True)
class RobotSpec:
    """Everything Harmon needs to know about a robot besides its URDF."""

    name: str
    description: str  # URDF stem in fourier-robot-descriptions
    root_frame: str
    sole_offset: float  # [m] foot frame height above the sole
    sole_half_length: float  # [m]
    sole_half_width: float  # [m]
    sole_center_x: float  # [m]
    default_finger_velocity: float  # [rad/s]
    default_acceleration: float  # [rad/s^2]
    groups: dict[str, tuple[str, ...]]
    fingers: dict[str, dict[str, str]]  # side -> role -> actuated joint
    keypoints: dict[str, str]  # keypoint -> frame
    retarget_frames: dict[str, str]  # SMPL joint -> frame
    t_pose: dict[str, float] = field(default_factory=dict)  # joint -> [rad]

    @property
    def foot_frames(self) -> tuple[str, str]:
        return self.keypoints["left_foot"], self.keypoints["right_foot"]


def available() -> list[str]:
    """Names of the registered robots."""
    return sorted(p.stem for p in SPEC_DIR.glob("*.toml"))


@cache
def get_spec(name: str) -> RobotSpec:
    path = SPEC_DIR / f"{name}.toml"
    if not path.is_file():
        raise UnknownNameError("robot", name, available())
    raw = tomllib.loads(path.read_text())
    return RobotSpec(
        name=raw["name"],
        description=raw["description"],
        root_frame=raw["root_frame"],
        sole_offset=float(raw["sole_offset"]),
        sole_half_length=float(raw["sole_half_length"]),
        sole_half_width=float(raw["sole_half_width"]),
        sole_center_x=float(raw["sole_center_x"]),
        default_finger_velocity=float(raw["default_finger_velocity"]),
        default_acceleration=float(raw["default_acceleration"]),
        groups={g: tuple(raw["groups"][g]) for g in GROUPS},
        fingers={side: dict(roles) for side, roles in raw["fingers"].items()},
        keypoints=dict(raw["keypoints"]),
        retarget_frames=dict(raw["retarget"]["frames"]),
        t_pose={k: float(v) for k, v in raw["retarget"].get("t_pose", {}).items()},
    )
