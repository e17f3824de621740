"""The IK's frame tasks, stacked: every position and orientation target of a frame in one residual.

A position task on frame ``f`` has the error ``e = p_f - p_target`` (world frame, [m]); an
orientation task the error ``e = log(R_f R_target^T)`` (world-frame rotation vector, [rad]). Along a
tangent step ``dq`` the position error moves by ``J_lin dq`` exactly to first order, and the
orientation error by ``J_ang dq`` at the target (``J_lin``, ``J_ang``: the frame's world-aligned
Jacobians, ``FrameKinematics.jacobians``; away from the target the derivative of ``log`` bends it,
which the step, a Gauss-Newton one, leaves out). With costs ``w`` the tasks contribute
``1/2 |W (J dq + e)|^2`` to the QP, as pink's ``FrameTask`` does, plus a Levenberg-Marquardt damping
of ``lm_damping |W e|^2`` on every coordinate.

Target rotations in ``IkTargets`` have the frame's neutral rotation taken out (identity means "as
at the neutral pose"); ``stack`` puts it back once per solve.
"""

from __future__ import annotations

import numpy as np

from harmon.geometry import matrix_to_axis_angle
from harmon.retarget.config import IkConfig
from harmon.retarget.context import FrameContext, StackedTargets
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.targets import IkTargets
from harmon.retarget.tasks.base import Task


class FrameTasks(Task):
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
        self._convergence_rows = self.position_rows[self.convergence]  # (K,) their frames' rows
        self.lm_damping = config.lm_damping
        self.level_sole_height = config.level_sole_height  # [m]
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
                cost[:, k] *= targets.level_sole(name, self.level_sole_height)
        clearance = np.stack(
            [np.where(targets.stance[s], 0.0, targets.clearance[s]) for s in ("left", "right")], axis=1
        )
        return StackedTargets(
            positions=positions,
            rotations=rotations,
            orientation_cost=cost,
            clearance=clearance,
            touching=dict(targets.touching),
        )

    # ---- the convergence test of a frame ----------------------------------------------------
    def position_errors(self, kinematics: FrameKinematics, targets: StackedTargets, t: int) -> np.ndarray:
        """(P, 3) [m] current minus target position of every position task at frame ``t``."""
        return kinematics.pos[self.position_rows] - targets.positions[t]

    def convergence_errors(self, kinematics: FrameKinematics, targets: StackedTargets, t: int) -> np.ndarray:
        """(K, 3) [m] current minus target position of the tasks that decide when a frame has converged."""
        return kinematics.pos[self._convergence_rows] - targets.positions[t, self.convergence]

    def convergence_error(self, kinematics: FrameKinematics, targets: StackedTargets, t: int) -> float:
        """[m] largest position error among the tasks that decide when a frame has converged."""
        e = self.convergence_errors(kinematics, targets, t)
        return float(np.einsum("ki,ki->k", e, e).max()) ** 0.5

    def predicted_errors(
        self, kinematics: FrameKinematics, targets: StackedTargets, t: int, dq: np.ndarray
    ) -> np.ndarray:
        """(K, 3) [m] the convergence tasks' errors after the step ``dq`` (nv,) as the linear model
        predicts them (``e + J dq``), at the configuration before the step."""
        linear, _ = kinematics.jacobians()
        return self.convergence_errors(kinematics, targets, t) + linear[self._convergence_rows] @ dq

    # ---- the task -------------------------------------------------------------------------
    def _rotation_errors(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(O, 3) [rad] ``log(R_f R_target^T)`` of every orientation task."""
        current = kinematics.rot[self.orientation_rows]
        return _rotation_vectors(np.einsum("kij,klj->kil", current, frame.targets.rotations[frame.t]))

    def compute_error(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(3P + 3O,) position errors [m], then orientation errors [rad]."""
        position = self.position_errors(kinematics, frame.targets, frame.t)
        return np.concatenate([position.ravel(), self._rotation_errors(kinematics, frame).ravel()])

    def compute_jacobian(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(3P + 3O, nv) the frames' linear Jacobians, then their angular ones."""
        linear, angular = kinematics.jacobians()
        nv = kinematics.model.nv
        return np.concatenate(
            [linear[self.position_rows].reshape(-1, nv), angular[self.orientation_rows].reshape(-1, nv)]
        )

    def compute_cost(self, kinematics: FrameKinematics, frame: FrameContext) -> np.ndarray:
        """(3P + 3O,) [cost]/[m] then [cost]/[rad]; an ankle's orientation cost is zero while its sole may tilt."""
        return np.repeat(np.concatenate([self.position_cost, frame.targets.orientation_cost[frame.t]]), 3)

    def add_objective(
        self, hessian: np.ndarray, linear: np.ndarray, kinematics: FrameKinematics, frame: FrameContext
    ) -> None:
        """The terms of ``Task.add_objective`` from the stacked Jacobians in one product, plus the damping."""
        w_rot = frame.targets.orientation_cost[frame.t]  # (O,)
        lin, ang = kinematics.jacobians()
        nv = kinematics.model.nv
        jac = np.concatenate(
            [
                (lin[self.position_rows] * self._position_weight3).reshape(-1, nv),
                (ang[self.orientation_rows] * w_rot[:, None, None]).reshape(-1, nv),
            ]
        )  # (3P + 3O, nv) weighted
        position = self.position_errors(kinematics, frame.targets, frame.t)
        residual = np.concatenate(
            [
                (position * self._position_weight1).ravel(),
                (self._rotation_errors(kinematics, frame) * w_rot[:, None]).ravel(),
            ]
        )
        hessian += jac.T @ jac
        hessian.flat[:: nv + 1] += self.lm_damping * float(residual @ residual)
        linear += jac.T @ residual


def _rotation_vectors(rot: np.ndarray) -> np.ndarray:
    """(O, 3) [rad] rotation vectors of ``rot`` (O, 3, 3): the skew part's direction, the trace's angle;
    ``matrix_to_axis_angle`` (through the quaternion) where the angle nears a half turn."""
    flat = rot.reshape(len(rot), 9)
    vec = 0.5 * (flat[:, _SKEW_AB] - flat[:, _SKEW_BA])  # sin(angle) * axis
    cos = 0.5 * (rot[:, 0, 0] + rot[:, 1, 1] + rot[:, 2, 2]) - 0.5
    if cos.min() < -0.9:
        return matrix_to_axis_angle(rot)
    sin = np.sqrt(np.einsum("ki,ki->k", vec, vec))
    return vec * (np.arctan2(sin, cos) / np.maximum(sin, 1e-12))[:, None]


# vee(R - R^T) / 2 = (R21 - R12, R02 - R20, R10 - R01) / 2, as indices into R's 9 entries
_SKEW_AB = np.array([7, 2, 3])  # R21, R02, R10
_SKEW_BA = np.array([5, 6, 1])  # R12, R20, R01


__all__ = ["FrameTasks"]
