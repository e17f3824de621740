"""A serial chain of revolute joints hanging from the floating base, evaluated for all frames at once.

The legs are short chains (six joints on the GR1), and the filter evaluates them for every frame
several times, so their kinematics is written out in numpy over the frame axis instead of one
Pinocchio call per frame: joint ``j`` sits at ``M_j`` (its placement in its parent joint's frame,
from the model) and turns by ``q_j`` about its axis; the tip frame is fixed to the last joint.
The Jacobian of the tip (world-aligned, at the tip) has the columns ``(a_j x (p_tip - p_j), a_j)``
for joint axes ``a_j`` through ``p_j``. Each joint's body (its mass and centre of mass, what the
model lumps onto that joint) moves with it, which gives the chain's share of the centre of mass.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from harmon.errors import InputError


class UnsupportedChain(InputError):
    """A robot whose legs (or waist) are not a plain chain of revolute joints from the pelvis."""


_AXES = {"JointModelRX": (1.0, 0.0, 0.0), "JointModelRY": (0.0, 1.0, 0.0), "JointModelRZ": (0.0, 0.0, 1.0)}
_PLANES = {0: (1, 2), 1: (2, 0), 2: (0, 1)}  # axis -> the two coordinates a rotation about it mixes


@dataclass(frozen=True)
class Chain:
    q_index: np.ndarray  # (k,) configuration indices of the joints, base to tip
    rot: np.ndarray  # (k, 3, 3) joint placements in their parent joint's frame: rotations ...
    pos: np.ndarray  # (k, 3) [m] ... and translations
    axis: np.ndarray  # (k, 3) unit joint axes in their own frames
    tip_rot: np.ndarray  # (3, 3) tip frame in the last joint's frame
    tip_pos: np.ndarray  # (3,) [m]
    mass: np.ndarray  # (k,) [kg] bodies moving with each joint
    lever: np.ndarray  # (k, 3) [m] their centres of mass in the joint frames
    lower: np.ndarray  # (k,) [rad]
    upper: np.ndarray  # (k,) [rad]


@dataclass(frozen=True)
class ChainState:
    """The chain evaluated over T frames."""

    joint_pos: np.ndarray  # (T, k, 3) [m] joint origins in the world
    joint_axis: np.ndarray  # (T, k, 3) world joint axes
    tip_pos: np.ndarray  # (T, 3) [m]
    tip_rot: np.ndarray  # (T, 3, 3)
    body_com: np.ndarray  # (T, k, 3) [m] the joints' bodies' centres of mass

    def take(self, rows: np.ndarray) -> ChainState:
        """The state of the frames ``rows`` (index or mask) only."""
        return ChainState(
            self.joint_pos[rows], self.joint_axis[rows], self.tip_pos[rows], self.tip_rot[rows], self.body_com[rows]
        )

    def jacobian(self) -> np.ndarray:
        """(T, 6, k) world-aligned Jacobian of the tip: linear rows, then angular."""
        arm = self.tip_pos[:, None, :] - self.joint_pos  # (T, k, 3)
        return np.concatenate([np.cross(self.joint_axis, arm), self.joint_axis], axis=2).transpose(0, 2, 1)


def chain_to(model: pin.Model, frame: int, joints: set[str]) -> Chain:
    """The chain of the joints named in ``joints`` that carry ``frame``; they must hang from the base
    (joint 1) one after the other and be revolute about a frame axis."""
    parent = model.frames[frame].parentJoint
    ids = [j for j in model.supports[parent] if model.names[j] in joints]
    if not ids or model.parents[ids[0]] != 1 or ids[-1] != parent:
        raise UnsupportedChain(model.frames[frame].name, "is not at the end of a joint chain hanging from the pelvis")
    rot, pos, axis = [], [], []
    for k, j in enumerate(ids):
        kind = model.joints[j].shortname()
        if kind not in _AXES or (k and model.parents[j] != ids[k - 1]):
            raise UnsupportedChain(model.names[j], f"is a {kind}; the dynamics filter needs a chain of revolute joints")
        placement = model.jointPlacements[j]
        rot.append(placement.rotation)
        pos.append(placement.translation)
        axis.append(_AXES[kind])
    tip = model.frames[frame].placement
    q_index = np.array([model.joints[j].idx_q for j in ids])
    return Chain(
        q_index=q_index,
        rot=np.array(rot),
        pos=np.array(pos),
        axis=np.array(axis),
        tip_rot=tip.rotation.copy(),
        tip_pos=tip.translation.copy(),
        mass=np.array([model.inertias[j].mass for j in ids]),
        lever=np.array([model.inertias[j].lever for j in ids]),
        lower=model.lowerPositionLimit[q_index].copy(),
        upper=model.upperPositionLimit[q_index].copy(),
    )


def base_placements(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(T, 3, 3) rotations and (T, 3) [m] positions of the floating base in configurations (T, nq)."""
    x, y, z, w = q[:, 3], q[:, 4], q[:, 5], q[:, 6]  # Pinocchio stores xyzw
    rot = np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )
    return rot, q[:, :3]


def _turned(rot: np.ndarray, axis: np.ndarray, cos: np.ndarray, sin: np.ndarray) -> np.ndarray:
    """(T, 3, 3) ``rot`` (T, 3, 3, changed in place) followed by a turn about its own frame axis
    ``axis`` (3,) by the angle whose cosine and sine are ``cos``, ``sin`` (T,): only the two columns
    the turn mixes change."""
    k = int(np.argmax(axis))
    i, j = _PLANES[k]
    c, s = cos[:, None], sin[:, None]
    col_i, col_j = rot[:, :, i].copy(), rot[:, :, j].copy()
    rot[:, :, i] = col_i * c + col_j * s  # in place: ``rot`` is a fresh product
    rot[:, :, j] = col_j * c - col_i * s
    return rot


def _apply(rot: np.ndarray, other: np.ndarray) -> np.ndarray:
    """``rot`` (T, 3, 3) times one vector (3,) or matrix (3, 3), as a single (3 T, 3) product."""
    n = len(rot)
    return (rot.reshape(3 * n, 3) @ other).reshape(n, 3, *other.shape[1:])


def evaluate(chain: Chain, q: np.ndarray, base: tuple[np.ndarray, np.ndarray] | None = None) -> ChainState:
    """The chain's kinematics over configurations ``q`` (T, nq); ``base``: their ``base_placements``
    where the caller has them already."""
    rot, pos = base_placements(q) if base is None else base
    angles = q[:, chain.q_index]  # (T, k)
    cos, sin = np.cos(angles), np.sin(angles)
    n, k = angles.shape
    joint_pos, joint_axis, body_com = np.empty((n, k, 3)), np.empty((n, k, 3)), np.empty((n, k, 3))
    for j in range(k):
        pos = pos + _apply(rot, chain.pos[j])
        rot = _turned(_apply(rot, chain.rot[j]), chain.axis[j], cos[:, j], sin[:, j])
        joint_pos[:, j] = pos
        joint_axis[:, j] = rot[:, :, int(np.argmax(chain.axis[j]))]
        body_com[:, j] = pos + _apply(rot, chain.lever[j])
    return ChainState(joint_pos, joint_axis, pos + _apply(rot, chain.tip_pos), _apply(rot, chain.tip_rot), body_com)


__all__ = ["Chain", "ChainState", "UnsupportedChain", "base_placements", "chain_to", "evaluate"]
