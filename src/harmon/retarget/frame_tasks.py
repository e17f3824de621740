"""The IK's frame tasks, stacked: every position and orientation target of a frame in one residual.

A position task on frame ``f`` has the error ``e = p_target - p_f`` (world frame, [m]); an
orientation task the error ``e = log(R_target R_f^T)`` (world-frame rotation vector, [rad]). Both
are first-order in the tangent displacement ``dq``: ``e(q + dq) ~ e(q) - J dq`` with ``J`` the
frame's linear or angular world-aligned Jacobian (``FrameKinematics.jacobians``). With costs ``w``
the tasks contribute ``1/2 |W (J dq - e)|^2`` to the QP, as pink's ``FrameTask`` does.

Target rotations in ``IkTargets`` have the frame's neutral rotation taken out (identity means "as
at the neutral pose"); ``stack`` puts it back once per solve.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.geometry import matrix_to_axis_angle
from harmon.retarget.config import IkConfig
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.targets import IkTargets


@dataclass(frozen=True)
class StackedTargets:
    """Every frame task's target and cost over a motion, as arrays."""

    positions: np.ndarray  # (T, P, 3) [m] position targets
    rotations: np.ndarray  # (T, O, 3, 3) target frame rotations (neutral rotation included)
    orientation_cost: np.ndarray  # (T, O) [cost]/[rad], zero where a task is off
    clearance: np.ndarray  # (T, 2) [m] least height of the left and right sole's corners

    @property
    def num_frames(self) -> int:
        return int(self.positions.shape[0])


class FrameTasks:
    """Position tasks on ``P`` frames and orientation tasks on ``O`` frames of a ``FrameKinematics``."""

    def __init__(
        self, kinematics: FrameKinematics, frames: dict[str, str], neutral: dict[str, np.ndarray], config: IkConfig
    ) -> None:
        self.position_names = tuple(config.position_costs)
        self.orientation_names = tuple(config.orientation_costs)
        self.position_rows = np.array([kinematics.index(frames[n]) for n in self.position_names])
        self.orientation_rows = np.array([kinematics.index(frames[n]) for n in self.orientation_names])
        self.position_cost = np.array([config.position_costs[n] for n in self.position_names])  # (P,)
        self.orientation_base_cost = np.array([config.orientation_costs[n] for n in self.orientation_names])
        self.neutral = neutral  # SMPL joint -> (3, 3) frame rotation at the neutral pose
        self.convergence = np.array([self.position_names.index(n) for n in config.convergence_tasks])
        self.lm_damping = config.lm_damping
        self._position_weight3 = self.position_cost[:, None, None]  # (P, 1, 1)
        self._position_weight1 = self.position_cost[:, None]  # (P, 1)

    def stack(self, targets: IkTargets) -> StackedTargets:
        """Arrays of ``targets`` in task order; ankles keep their orientation only while their sole stays level."""
        n = targets.num_frames
        positions = np.stack([targets.positions[name] for name in self.position_names], axis=1)
        rotations = np.empty((n, len(self.orientation_names), 3, 3))
        cost = np.tile(self.orientation_base_cost, (n, 1))
        for k, name in enumerate(self.orientation_names):
            if name in targets.rotations:
                rotations[:, k] = targets.rotations[name] @ self.neutral[name]
            else:
                rotations[:, k] = self.neutral[name]
                cost[:, k] = 0.0
            if name in targets.level_sole_joints:
                cost[:, k] *= targets.level_sole(name)
        clearance = np.stack(
            [np.where(targets.stance[s], 0.0, targets.clearance[s]) for s in ("left", "right")], axis=1
        )
        return StackedTargets(positions=positions, rotations=rotations, orientation_cost=cost, clearance=clearance)

    def position_errors(self, kinematics: FrameKinematics, targets: StackedTargets, t: int) -> np.ndarray:
        """(P, 3) [m] target minus current position of every position task at frame ``t``."""
        return targets.positions[t] - kinematics.pos[self.position_rows]

    def convergence_error(self, position_errors: np.ndarray) -> float:
        """[m] largest position error among the tasks that decide when a frame has converged."""
        e = position_errors[self.convergence]
        return float(np.einsum("ki,ki->k", e, e).max()) ** 0.5

    def objective(
        self, kinematics: FrameKinematics, targets: StackedTargets, t: int, position_errors: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """QP Hessian (nv, nv) and linear term (nv,) of the frame tasks at frame ``t``."""
        w_rot = targets.orientation_cost[t]  # (O,)
        rot_err = _rotation_error(
            np.einsum("kij,klj->kil", targets.rotations[t], kinematics.rot[self.orientation_rows])
        )
        linear, angular = kinematics.jacobians()
        nv = kinematics.model.nv
        jac = np.concatenate(
            [
                (linear[self.position_rows] * self._position_weight3).reshape(-1, nv),
                (angular[self.orientation_rows] * w_rot[:, None, None]).reshape(-1, nv),
            ]
        )  # (3P + 3O, nv) weighted
        residual = np.concatenate(
            [(position_errors * self._position_weight1).ravel(), (rot_err * w_rot[:, None]).ravel()]
        )
        hessian = jac.T @ jac
        hessian.flat[:: nv + 1] += self.lm_damping * float(residual @ residual)
        return hessian, -(jac.T @ residual)


def _rotation_error(rot: np.ndarray) -> np.ndarray:
    """(O, 3) [rad] rotation vectors of ``rot`` (O, 3, 3): the skew part's direction, the trace's angle;
    ``matrix_to_axis_angle`` (through the quaternion) where the angle nears a half turn."""
    vec = 0.5 * (rot[:, _SKEW_A, _SKEW_B] - rot[:, _SKEW_B, _SKEW_A])  # sin(angle) * axis
    cos = 0.5 * np.einsum("kii->k", rot) - 0.5
    if cos.min() < -0.9:
        return matrix_to_axis_angle(rot)
    sin = np.sqrt(np.einsum("ki,ki->k", vec, vec))
    return vec * (np.arctan2(sin, cos) / np.maximum(sin, 1e-12))[:, None]


_SKEW_A = np.array([2, 0, 1])  # vee(R - R^T) / 2 = (R21 - R12, R02 - R20, R10 - R01) / 2
_SKEW_B = np.array([1, 2, 0])


__all__ = ["FrameTasks", "StackedTargets"]
