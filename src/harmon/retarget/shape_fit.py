"""Fit the human body to the robot before IK.

Two ways, depending on what the motion carries:

* ``fit_smpl_shape``: with an SMPL model, solve for the shape ``beta`` and a global scale so the
  SMPL T-pose joints match the robot's T-pose keypoints. The rest joints are linear in ``beta``
  (``J = J0 + A beta``), so with ``u = s * beta`` the problem ``s*J0 + A u + t ~ P`` is linear in
  ``(s, u, t)``: one regularised least-squares solve gives the exact optimum.
* ``fit_segments``: with joint positions only, rebuild every frame with the robot's segment lengths
  while keeping the motion's bone directions; the root path is scaled by the leg-length ratio.

Both report the T-pose residual per joint pair in cm.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from harmon.retarget.arm_lift import lift_arms
from harmon.retarget.config import IkConfig
from harmon.retarget.robot_keypoints import t_pose_keypoints
from harmon.robots.model import RobotModel
from harmon.skeleton import INDEX, JOINT_NAMES, PARENTS
from harmon.types import HumanMotion

# Joints fixed to a rigid body of the robot: joint -> (anchor joint, body frame); they sit at the
# robot's offset from the anchor, turned with the human's pelvis or chest.
_RIGID = {
    "l_hip": ("pelvis", "pelvis"),
    "r_hip": ("pelvis", "pelvis"),
    "l_shoulder": ("spine3", "chest"),
    "r_shoulder": ("spine3", "chest"),
}
# Joints whose bone (parent -> joint) takes a robot length directly: joint -> (from, to) robot pair.
_DIRECT = {
    "l_knee": ("l_hip", "l_knee"),
    "r_knee": ("r_hip", "r_knee"),
    "l_ankle": ("l_knee", "l_ankle"),
    "r_ankle": ("r_knee", "r_ankle"),
    "l_elbow": ("l_shoulder", "l_elbow"),
    "r_elbow": ("r_shoulder", "r_elbow"),
    "l_wrist": ("l_elbow", "l_wrist"),
    "r_wrist": ("r_elbow", "r_wrist"),
}
# Chains of unmapped joints scaled together so that start -> end matches the robot's distance.
_CHAINS = {
    ("pelvis", "spine3"): ("spine1", "spine2", "spine3"),
    ("spine3", "head"): ("neck", "head"),
    ("spine3", "l_shoulder"): ("l_collar", "l_shoulder"),
    ("spine3", "r_shoulder"): ("r_collar", "r_shoulder"),
}
# Foot bones follow the leg's scale.
_FOLLOW = {"l_foot": "l_ankle", "r_foot": "r_ankle"}


@dataclass(frozen=True)
class ShapeFit:
    """Result of fitting the human to the robot."""

    human: HumanMotion  # the fitted motion, robot-sized
    method: str  # "smpl" or "segments"
    residual_cm: dict[str, float]  # T-pose residual per joint pair [cm]
    scale: float  # global scale applied to the root path (segments) or the body (smpl)
    betas: np.ndarray | None = None  # (B,) fitted SMPL shape, when method == "smpl"
    details: dict = field(default_factory=dict)

    def summary(self) -> dict:
        res = np.array(list(self.residual_cm.values()))
        return {
            "method": self.method,
            "scale": self.scale,
            "residual_cm": self.residual_cm,
            "residual_mean_cm": float(res.mean()) if res.size else 0.0,
            "residual_max_cm": float(res.max()) if res.size else 0.0,
            **({"betas": self.betas.tolist()} if self.betas is not None else {}),
            **self.details,
        }


def _bone_scales(joints: np.ndarray, robot_kp: dict[str, np.ndarray]) -> np.ndarray:
    """(22,) factor for each bone parent -> joint so the fitted skeleton has the robot's lengths."""
    scale = np.ones(len(JOINT_NAMES))
    length = np.linalg.norm(joints[:, 1:] - joints[:, np.array(PARENTS[1:])], axis=-1).mean(axis=0)
    length = np.concatenate([[1.0], length])  # (22,) mean human bone length [m]
    for joint, (a, b) in _DIRECT.items():
        scale[INDEX[joint]] = np.linalg.norm(robot_kp[b] - robot_kp[a]) / max(length[INDEX[joint]], 1e-6)
    for (start, end), chain in _CHAINS.items():
        human = np.linalg.norm(joints[:, INDEX[end]] - joints[:, INDEX[start]], axis=-1).mean()
        factor = np.linalg.norm(robot_kp[end] - robot_kp[start]) / max(human, 1e-6)
        for j in chain:
            scale[INDEX[j]] = factor
    for joint, (anchor, _) in _RIGID.items():
        human = np.linalg.norm(joints[:, INDEX[joint]] - joints[:, INDEX[anchor]], axis=-1).mean()
        scale[INDEX[joint]] = np.linalg.norm(robot_kp[joint] - robot_kp[anchor]) / max(human, 1e-6)
    for joint, leg in _FOLLOW.items():
        scale[INDEX[joint]] = scale[INDEX[leg]]
    return scale


def body_frames(joints: np.ndarray) -> dict[str, np.ndarray]:
    """(T, 3, 3) pelvis and chest rotations of a human motion (x forward, y left, z up)."""
    from harmon.retarget.targets import frame_from_axes

    i = INDEX
    return {
        "pelvis": frame_from_axes(
            joints[:, i["l_hip"]] - joints[:, i["r_hip"]], joints[:, i["spine3"]] - joints[:, i["pelvis"]]
        ),
        "chest": frame_from_axes(
            joints[:, i["l_shoulder"]] - joints[:, i["r_shoulder"]], joints[:, i["neck"]] - joints[:, i["spine3"]]
        ),
    }


def _rebuild(
    joints: np.ndarray,
    scale: np.ndarray,
    root: np.ndarray,
    lengths: dict[int, float],
    rigid: dict[int, tuple[int, np.ndarray, np.ndarray]],
) -> np.ndarray:
    """Joints (T, 22, 3) rebuilt from ``root``. Joints in ``rigid`` sit at anchor + R (T, 3, 3) @ offset;
    bones in ``lengths`` get exactly that length [m] along their direction in each frame; the others
    are multiplied by ``scale``."""
    out = np.empty_like(joints)
    out[:, 0] = root
    for j in range(1, len(JOINT_NAMES)):
        p = PARENTS[j]
        bone = joints[:, j] - joints[:, p]
        if j in rigid:
            anchor, rot, offset = rigid[j]
            out[:, j] = out[:, anchor] + rot @ offset
        elif j in lengths:
            norm = np.maximum(np.linalg.norm(bone, axis=-1, keepdims=True), 1e-9)
            out[:, j] = out[:, p] + bone / norm * lengths[j]
        else:
            out[:, j] = out[:, p] + bone * scale[j]
    return out


def _leg_length(kp: dict[str, np.ndarray]) -> float:
    return float(np.linalg.norm(kp["l_hip"] - kp["l_knee"]) + np.linalg.norm(kp["l_knee"] - kp["l_ankle"]))


def human_t_pose(joints: np.ndarray) -> dict[str, np.ndarray]:
    """A T pose with the motion's mean bone lengths: legs down, arms out, spine up (pelvis at 0)."""
    length = np.linalg.norm(joints[:, 1:] - joints[:, np.array(PARENTS[1:])], axis=-1).mean(axis=0)
    bone = dict(zip(JOINT_NAMES[1:], length))
    hip_w = np.linalg.norm(joints[:, INDEX["l_hip"]] - joints[:, INDEX["r_hip"]], axis=-1).mean() / 2
    sh_w = np.linalg.norm(joints[:, INDEX["l_shoulder"]] - joints[:, INDEX["r_shoulder"]], axis=-1).mean() / 2
    up, left = np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0])
    hip_drop = np.sqrt(max(bone["l_hip"] ** 2 - hip_w**2, 0.0))
    spine = bone["spine1"] + bone["spine2"] + bone["spine3"]
    kp = {"pelvis": np.zeros(3), "spine3": spine * up}
    kp["head"] = kp["spine3"] + (bone["neck"] + bone["head"]) * up
    for side, s in (("l", 1.0), ("r", -1.0)):
        kp[f"{side}_hip"] = s * hip_w * left - hip_drop * up
        kp[f"{side}_knee"] = kp[f"{side}_hip"] - bone[f"{side}_knee"] * up
        kp[f"{side}_ankle"] = kp[f"{side}_knee"] - bone[f"{side}_ankle"] * up
        kp[f"{side}_shoulder"] = kp["spine3"] + s * sh_w * left
        kp[f"{side}_elbow"] = kp[f"{side}_shoulder"] + s * bone[f"{side}_elbow"] * left
        kp[f"{side}_wrist"] = kp[f"{side}_elbow"] + s * bone[f"{side}_wrist"] * left
    return kp


def _residual(human: dict[str, np.ndarray], robot: dict[str, np.ndarray]) -> dict[str, float]:
    return {n: float(100.0 * np.linalg.norm(human[n] - robot[n])) for n in robot}


def fit_segments(human: HumanMotion, robot: RobotModel, config: IkConfig | None = None) -> ShapeFit:
    """Robot-sized skeleton keeping the motion's bone directions; root path scaled by leg ratio; raised
    arms lifted to keep their height relative to the head (``config.arm_lift``)."""
    config = config or IkConfig()
    robot_kp = t_pose_keypoints(robot)
    joints = human.joints
    scale = _bone_scales(joints, robot_kp)
    tpose = human_t_pose(joints)
    leg_ratio = _leg_length(robot_kp) / max(_leg_length(tpose), 1e-6)
    root = joints[:, 0] * leg_ratio
    lengths = {INDEX[j]: float(np.linalg.norm(robot_kp[b] - robot_kp[a])) for j, (a, b) in _DIRECT.items()}
    frames = body_frames(joints)
    rigid = {
        INDEX[j]: (INDEX[anchor], frames[body], robot_kp[j] - robot_kp[anchor]) for j, (anchor, body) in _RIGID.items()
    }
    fitted = _rebuild(joints, scale, root, lengths, rigid)
    if config.arm_lift:
        fitted = lift_arms(joints, fitted, robot_kp, config.arm_reach_share)
    # residual of the motion's own T pose (pelvis-relative), before and after the fit
    fitted_t = human_t_pose(fitted)
    tpose_fit = {n: fitted_t[n] for n in robot_kp}
    return ShapeFit(
        human=human.with_joints(fitted),
        method="segments",
        residual_cm=_residual(tpose_fit, robot_kp),
        scale=float(leg_ratio),
        details={"residual_before_cm": _residual(tpose, robot_kp)},
    )


def fit_smpl_shape(
    j0: np.ndarray, shapedirs: np.ndarray, robot: RobotModel, regularisation: float = 1e-3
) -> tuple[np.ndarray, float, dict[str, float]]:
    """Shape ``beta`` and scale ``s`` matching SMPL T-pose joints to the robot's T pose.

    ``j0`` (24, 3) rest joints at beta = 0 and ``shapedirs`` (24, 3, B) their linear change with
    beta, both in Harmon's frame (z up, facing +x), pelvis-relative. Returns (beta, s, residual_cm).
    """
    robot_kp = t_pose_keypoints(robot)
    names = list(robot_kp)
    idx = np.array([INDEX[n] for n in names])
    target = np.stack([robot_kp[n] for n in names])  # (K, 3)
    k, b = len(names), shapedirs.shape[-1]
    # unknowns x = [s, u (B), t (3)], model s*J0 + A u + t
    a = np.zeros((k * 3, 1 + b + 3))
    a[:, 0] = j0[idx].reshape(-1)
    a[:, 1 : 1 + b] = shapedirs[idx].reshape(k * 3, b)
    a[:, 1 + b :] = np.tile(np.eye(3), (k, 1))
    reg = np.zeros((b, 1 + b + 3))
    reg[:, 1 : 1 + b] = np.sqrt(regularisation) * np.eye(b)
    x, *_ = np.linalg.lstsq(np.vstack([a, reg]), np.concatenate([target.reshape(-1), np.zeros(b)]), rcond=None)
    s, u, t = float(x[0]), x[1 : 1 + b], x[1 + b :]
    betas = u / s
    fitted = s * (j0 + shapedirs @ betas) + t  # (24, 3)
    residual = {n: float(100.0 * np.linalg.norm(fitted[INDEX[n]] - robot_kp[n])) for n in names}
    return betas, s, residual
