"""A parametrised 22-joint body: rest bone offsets of a typical adult and forward kinematics.

Frame: z up, x forward, y to the person's left, metres. Offsets are child-minus-parent in the
parent's rest frame (SMPL-like proportions, left/right symmetric). The trunk and head are driven
by joint rotations; each limb bone by its rotated rest direction (a swing; the twist about a bone
moves no joint), so every bone keeps its length in every frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from harmon.geometry import rpy_to_matrix, unit
from harmon.skeleton import INDEX, NUM_JOINTS

REFERENCE_HEIGHT = 1.72  # [m] standing height of the offsets below
STAND_REACH = 0.985  # hip-to-ankle distance when standing, as a fraction of the leg length

_LEFT_OFFSETS: dict[str, tuple[float, float, float]] = {
    "hip": (-0.005, 0.065, -0.09),
    "knee": (0.0, 0.01, -0.385),
    "ankle": (-0.03, -0.005, -0.40),
    "foot": (0.125, 0.025, -0.06),
    "collar": (-0.01, 0.075, 0.12),
    "shoulder": (-0.01, 0.12, 0.03),
    "elbow": (0.0, 0.26, 0.0),
    "wrist": (0.0, 0.25, 0.0),
}
_CENTRE_OFFSETS: dict[str, tuple[float, float, float]] = {
    "spine1": (-0.01, 0.0, 0.11),
    "spine2": (0.01, 0.0, 0.135),
    "spine3": (0.0, 0.0, 0.055),
    "neck": (-0.015, 0.0, 0.215),
    "head": (-0.007, 0.0, 0.103),  # along the neck bone: the head sits level on the chest at rest
}
SPINE_SHARE = (0.3, 0.35, 0.35)  # share of the trunk bend taken by spine1, spine2, spine3


def _offsets(scale: float) -> np.ndarray:
    off = np.zeros((NUM_JOINTS, 3))
    for name, value in _CENTRE_OFFSETS.items():
        off[INDEX[name]] = value
    for part, (x, y, z) in _LEFT_OFFSETS.items():
        off[INDEX[f"l_{part}"]] = (x, y, z)
        off[INDEX[f"r_{part}"]] = (x, -y, z)
    return off * scale


@dataclass(frozen=True)
class Body:
    """Rest geometry of one body; all lengths in metres."""

    height: float = REFERENCE_HEIGHT  # [m]
    offsets: np.ndarray = field(init=False, repr=False, compare=False)  # (22, 3) [m]

    def __post_init__(self) -> None:
        object.__setattr__(self, "offsets", _offsets(self.height / REFERENCE_HEIGHT))

    def length(self, joint: str) -> float:
        """[m] length of the bone ending at ``joint``."""
        return float(np.linalg.norm(self.offsets[INDEX[joint]]))

    @property
    def thigh(self) -> float:
        return self.length("l_knee")

    @property
    def shin(self) -> float:
        return self.length("l_ankle")

    @property
    def leg(self) -> float:
        return self.thigh + self.shin

    @property
    def upper_arm(self) -> float:
        return self.length("l_elbow")

    @property
    def forearm(self) -> float:
        return self.length("l_wrist")

    @property
    def ankle_height(self) -> float:
        """[m] ankle above the floor with the foot flat (toe-ball joint on the floor)."""
        return float(-self.offsets[INDEX["l_foot"], 2])

    @property
    def pelvis_height(self) -> float:
        """[m] pelvis above the floor when standing with nearly straight legs."""
        hip_drop = -self.offsets[INDEX["l_hip"], 2]
        return float(self.ankle_height + STAND_REACH * self.leg + hip_drop)

    def foot_home(self, side: int) -> np.ndarray:
        """(3,) [m] standing ankle position relative to the pelvis ground point; side 0 left, 1 right."""
        o = self.offsets
        s = "lr"[side]
        y = o[INDEX[f"{s}_hip"], 1] + o[INDEX[f"{s}_knee"], 1] + o[INDEX[f"{s}_ankle"], 1]
        return np.array([0.0, y, self.ankle_height])

    def shoulder_in_chest(self, side: int) -> np.ndarray:
        """(3,) [m] shoulder joint in the chest (spine3) frame with the collar at rest."""
        s = "lr"[side]
        return self.offsets[INDEX[f"{s}_collar"]] + self.offsets[INDEX[f"{s}_shoulder"]]

    def in_chest(self, joint: str) -> np.ndarray:
        """(3,) [m] rest position of a trunk/head joint in the chest (spine3) frame."""
        o = self.offsets
        chain = {
            "pelvis": -(o[INDEX["spine1"]] + o[INDEX["spine2"]] + o[INDEX["spine3"]]),
            "neck": o[INDEX["neck"]],
            "head": o[INDEX["neck"]] + o[INDEX["head"]],
        }
        return chain[joint].copy()


def apply(rot: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """(T, 3): each (T, 3, 3) rotation applied to a (3,) or (T, 3) vector."""
    return np.einsum("tij,tj->ti", rot, np.broadcast_to(vec, rot.shape[:-1]))


def two_bone(
    root: np.ndarray, target: np.ndarray, pole: np.ndarray, a: float, b: float
) -> tuple[np.ndarray, np.ndarray]:
    """Middle joint and reached end (both (..., 3)) of a two-bone chain of lengths ``a``, ``b``.

    The middle joint bends toward ``pole`` (a direction); a target out of reach is approached
    along the straight chain, one too close is pushed out to the shortest reachable distance.
    """
    d = target - root
    dist = np.linalg.norm(d, axis=-1, keepdims=True)
    dhat = d / np.maximum(dist, 1e-9)
    dist = np.clip(dist, abs(a - b) + 1e-3, (a + b) * 0.9995)
    cos_a = np.clip((a * a + dist * dist - b * b) / (2.0 * a * dist), -1.0, 1.0)
    perp = pole - np.sum(pole * dhat, axis=-1, keepdims=True) * dhat
    perp = unit(perp)
    middle = root + a * (cos_a * dhat + np.sqrt(1.0 - cos_a * cos_a) * perp)
    end = root + dist * dhat
    return middle, end


@dataclass(frozen=True)
class PoseArrays:
    """Everything forward kinematics needs, one row per frame."""

    pelvis: np.ndarray  # (T, 3) [m] world
    pelvis_rot: np.ndarray  # (T, 3, 3) world orientation of the pelvis
    spine: np.ndarray  # (T, 3) [rad] trunk bend (roll, pitch, yaw) shared over spine1..3
    neck: np.ndarray  # (T, 3) [rad] head relative to the chest (roll, pitch, yaw)
    collar: np.ndarray  # (2, T) [rad] shoulder elevation (shrug), left and right
    arm_upper: np.ndarray  # (2, T, 3) upper-arm directions in the chest frame
    arm_lower: np.ndarray  # (2, T, 3) forearm directions in the chest frame
    ankle: np.ndarray  # (2, T, 3) [m] world ankle targets
    foot_yaw: np.ndarray  # (2, T) [rad] world heading of each foot
    foot_pitch: np.ndarray  # (2, T) [rad] + toes down (heel raised)


def forward_kinematics(body: Body, pose: PoseArrays) -> np.ndarray:
    """(T, 22, 3) [m] joint positions."""
    o = body.offsets
    n = pose.pelvis.shape[0]
    j = np.zeros((n, NUM_JOINTS, 3))
    j[:, INDEX["pelvis"]] = pose.pelvis
    rot = pose.pelvis_rot
    for side in "lr":
        j[:, INDEX[f"{side}_hip"]] = pose.pelvis + apply(rot, o[INDEX[f"{side}_hip"]])
    parent = pose.pelvis
    for name, share in zip(("spine1", "spine2", "spine3"), SPINE_SHARE, strict=True):
        pos = parent + apply(rot, o[INDEX[name]])
        j[:, INDEX[name]] = pos
        rot = rot @ rpy_to_matrix(pose.spine * share)
        parent = pos
    chest = rot  # (T, 3, 3) spine3 world orientation
    chest_pos = parent
    neck = chest_pos + apply(chest, o[INDEX["neck"]])
    j[:, INDEX["neck"]] = neck
    j[:, INDEX["head"]] = neck + apply(chest @ rpy_to_matrix(pose.neck), o[INDEX["head"]])
    zero = np.zeros(n)
    for k, side in enumerate("lr"):
        sign = 1.0 if side == "l" else -1.0
        collar = chest_pos + apply(chest, o[INDEX[f"{side}_collar"]])
        j[:, INDEX[f"{side}_collar"]] = collar
        lift = rpy_to_matrix(np.stack([sign * pose.collar[k], zero, zero], axis=-1))
        shoulder = collar + apply(chest @ lift, o[INDEX[f"{side}_shoulder"]])
        elbow = shoulder + body.upper_arm * apply(chest, unit(pose.arm_upper[k]))
        j[:, INDEX[f"{side}_shoulder"]] = shoulder
        j[:, INDEX[f"{side}_elbow"]] = elbow
        j[:, INDEX[f"{side}_wrist"]] = elbow + body.forearm * apply(chest, unit(pose.arm_lower[k]))
        _leg(body, j, side, k, pose)
    return j


def _leg(body: Body, j: np.ndarray, side: str, k: int, pose: PoseArrays) -> None:
    """Fill knee, ankle and foot of one leg by two-bone IK to its ankle target (in place)."""
    hip = j[:, INDEX[f"{side}_hip"]]
    yaw = pose.foot_yaw[k]
    pitch = pose.foot_pitch[k]
    zero = np.zeros_like(yaw)
    foot_rot = rpy_to_matrix(np.stack([zero, pitch, yaw], axis=-1))  # (T, 3, 3)
    forward = np.stack([np.cos(yaw), np.sin(yaw), zero], axis=-1)
    leftward = np.stack([-np.sin(yaw), np.cos(yaw), zero], axis=-1)
    target = pose.ankle[k]
    dhat = unit(target - hip)
    outward = leftward if side == "l" else -leftward
    pole = np.cross(dhat, leftward) + 0.12 * outward  # knee bends in the foot's sagittal plane
    pole += 1e-3 * forward
    knee, ankle = two_bone(hip, target, pole, body.thigh, body.shin)
    j[:, INDEX[f"{side}_knee"]] = knee
    j[:, INDEX[f"{side}_ankle"]] = ankle
    j[:, INDEX[f"{side}_foot"]] = ankle + apply(foot_rot, body.offsets[INDEX[f"{side}_foot"]])
