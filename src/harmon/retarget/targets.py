"""Per-frame IK targets built from a robot-sized human motion."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from harmon.geometry import unit
from harmon.retarget.config import POSITION_COSTS, IkConfig
from harmon.retarget.footing import approach, plant, stance_mask, swing_clearance, swing_heading
from harmon.retarget.grounding import floating_correction
from harmon.robots.model import RobotModel
from harmon.skeleton import INDEX, LEFT_FOOT, RIGHT_FOOT
from harmon.types import HumanMotion


def frame_from_axes(left: np.ndarray, up: np.ndarray) -> np.ndarray:
    """(T, 3, 3) rotations with x forward, y ``left``, z ``up`` (orthonormalised, up kept)."""
    z = unit(up)
    y = unit(left - np.sum(left * z, axis=-1, keepdims=True) * z)
    x = np.cross(y, z)
    return np.stack([x, y, z], axis=-1)


def yaw_frames(forward: np.ndarray) -> np.ndarray:
    """(T, 3, 3) level rotations whose x axis is ``forward`` projected on the floor."""
    f = forward.copy()
    f[..., 2] = 0.0
    f = unit(f)
    z = np.broadcast_to(np.array([0.0, 0.0, 1.0]), f.shape)
    return np.stack([f, np.cross(z, f), z], axis=-1)


@dataclass(frozen=True)
class IkTargets:
    """World-frame targets for every IK task, one per frame."""

    fps: float  # [Hz]
    positions: dict[str, np.ndarray]  # SMPL joint -> (T, 3) [m]
    rotations: dict[str, np.ndarray]  # SMPL joint -> (T, 3, 3)
    stance: dict[str, np.ndarray]  # "left" / "right" -> (T,) bool foot contact
    # "left" / "right" -> (T,) [m] height the lowest sole corner of a swinging foot should keep
    clearance: dict[str, np.ndarray] = field(default_factory=dict)
    # (T,) [m] how far the body was lowered where the human floated (``grounding``)
    lowered: np.ndarray | None = None
    # body-part pair ("left_hand/right_hand") -> (T,) bool: frames where the description lets it touch
    touching: dict[str, np.ndarray] = field(default_factory=dict)

    level_sole_joints = ("l_ankle", "r_ankle")  # joints whose sole ``level_sole`` keeps flat

    @property
    def num_frames(self) -> int:
        return int(next(iter(self.positions.values())).shape[0])

    def level_sole(self, ankle: str, height: float) -> np.ndarray:
        """(T,) bool: frames where the foot of ``ankle`` should stay level: in contact, or its ankle
        less than ``height`` [m] above its lowest."""
        side = {"l_ankle": "left", "r_ankle": "right"}[ankle]
        z = self.positions[ankle][:, 2]
        return self.stance[side] | (z < z.min() + height)

    @property
    def grounded(self) -> np.ndarray | None:
        """(T,) bool: frames where a floating human was lowered (its lower foot stands), or None."""
        return None if self.lowered is None or not self.lowered.any() else self.lowered > 0.0

    def __post_init__(self) -> None:
        for side in ("left", "right"):
            self.clearance.setdefault(side, np.zeros(self.num_frames))

    def offset(self, joint: str, delta: np.ndarray) -> IkTargets:
        """Copy with ``delta`` (T, 3) [m] added to the position target of ``joint``."""
        positions = dict(self.positions)
        positions[joint] = positions[joint] + delta
        return replace(self, positions=positions)


def build_targets(human: HumanMotion, robot: RobotModel, config: IkConfig | None = None) -> IkTargets:
    """IK targets from a robot-sized human motion; soles planted during contact (``footing``)."""
    config = config or IkConfig()
    j = human.joints
    sole = robot.spec.sole_offset
    positions = {name: j[:, INDEX[name]].copy() for name in dict.fromkeys([*POSITION_COSTS, *config.position_costs])}
    stance = {
        side: stance_mask(j[:, ankle_i], human.fps, config)
        for side, (ankle_i, _) in (("left", LEFT_FOOT), ("right", RIGHT_FOOT))
    }
    # floor: stance ankles sit at the robot's ankle height above the sole
    lows = [
        j[stance[side], ankle_i, 2] if stance[side].any() else j[:, ankle_i, 2].min(keepdims=True)
        for side, (ankle_i, _) in (("left", LEFT_FOOT), ("right", RIGHT_FOOT))
    ]
    shift = sole - float(np.median(np.concatenate(lows)))
    for name in positions:
        positions[name][:, 2] += shift
    lowest = np.minimum(positions["l_ankle"][:, 2], positions["r_ankle"][:, 2])  # (T,) [m]
    lowered = floating_correction(lowest - sole, human.fps, config)
    if lowered.any():  # the human floated: lower the body, then find the contacts again
        for name in positions:
            positions[name][:, 2] -= lowered
        for side in ("left", "right"):
            stance[side] = stance_mask(positions[f"{side[0]}_ankle"], human.fps, config)
    rotations = _body_rotations(j)
    clearance: dict[str, np.ndarray] = {}
    for side, (ankle_i, foot_i) in (("left", LEFT_FOOT), ("right", RIGHT_FOOT)):
        name = f"{side[0]}_ankle"
        ankle = positions[name]
        ankle[:, 2] = np.maximum(ankle[:, 2], sole)
        rotations[name] = yaw_frames(j[:, foot_i] - j[:, ankle_i])
        plant(ankle, rotations[name], stance[side], sole)
        swing_heading(rotations[name], stance[side])
        ease = (config.approach_time * human.fps, config.approach_speed / human.fps)
        approach(ankle, stance[side], sole, config.approach_height, *ease)
        clearance[side] = swing_clearance(ankle, sole, config)
    return IkTargets(
        fps=human.fps, positions=positions, rotations=rotations, stance=stance, clearance=clearance, lowered=lowered
    )


def _body_rotations(j: np.ndarray) -> dict[str, np.ndarray]:
    """(T, 3, 3) pelvis, chest and head rotations of human joints ``j`` (T, 22, 3)."""
    left_hip_axis = j[:, INDEX["l_hip"]] - j[:, INDEX["r_hip"]]
    spine_up = j[:, INDEX["spine3"]] - j[:, INDEX["pelvis"]]
    shoulders = j[:, INDEX["l_shoulder"]] - j[:, INDEX["r_shoulder"]]
    chest_up = j[:, INDEX["neck"]] - j[:, INDEX["spine3"]]
    head_up = j[:, INDEX["head"]] - j[:, INDEX["neck"]]
    return {
        "pelvis": frame_from_axes(left_hip_axis, spine_up),
        "spine3": frame_from_axes(shoulders, chest_up),
        "head": frame_from_axes(shoulders, head_up),
    }
