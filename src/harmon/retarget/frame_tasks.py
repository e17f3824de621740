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
        # rows of the (2F * 3, nv) stack [linear Jacobians ; angular Jacobians] that the tasks use
        nf = len(kinematics.frames)
        self._rows = np.concatenate(
            [
                (3 * self.position_rows[:, None] + np.arange(3)).ravel(),
                (3 * (nf + self.orientation_rows[:, None]) + np.arange(3)).ravel(),
            ]
        )
        self._position_weight = np.repeat(self.position_cost, 3)  # (3P,)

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
        return float(np.sqrt(np.max(np.sum(position_errors[self.convergence] ** 2, axis=1))))

    def objective(
        self, kinematics: FrameKinematics, targets: StackedTargets, t: int, position_errors: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """QP Hessian (nv, nv) and linear term (nv,) of the frame tasks at frame ``t``."""
        rot_err = matrix_to_axis_angle(
            targets.rotations[t] @ kinematics.rot[self.orientation_rows].transpose(0, 2, 1)
        )  # (O, 3) [rad]
        weight = np.concatenate([self._position_weight, np.repeat(targets.orientation_cost[t], 3)])  # (3P + 3O,)
        linear, angular = kinematics.jacobians()
        nv = kinematics.model.nv
        jac = np.concatenate([linear.reshape(-1, nv), angular.reshape(-1, nv)])[self._rows] * weight[:, None]
        residual = np.concatenate([position_errors.ravel(), rot_err.ravel()]) * weight
        hessian = jac.T @ jac
        hessian.flat[:: nv + 1] += self.lm_damping * float(residual @ residual)
        return hessian, -(jac.T @ residual)


__all__ = ["FrameTasks", "StackedTargets"]
