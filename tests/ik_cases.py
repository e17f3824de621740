"""Configurations and frame contexts for the IK's task and limit tests."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from harmon.retarget.context import FrameContext, StackedTargets

DT = 1.0 / 30.0  # [s]
ELBOW = "right_elbow_pitch_joint"  # the GR1's


def random_q(model, rng) -> np.ndarray:
    """A configuration inside the joint limits, tilted and lifted, feet around the floor."""
    q = pin.neutral(model)
    lo, hi = model.lowerPositionLimit[7:], model.upperPositionLimit[7:]
    q[7:] = lo + (hi - lo) * rng.uniform(0.2, 0.8, size=len(lo))
    q[:3] = [0.1, -0.2, 0.85]
    q[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(*rng.uniform(-0.3, 0.3, size=3))).coeffs()
    return q


def context(
    retargeter,
    start: np.ndarray,
    clearance: tuple[float, float] = (0.0, 0.0),
    positions: np.ndarray | None = None,
    rotations: np.ndarray | None = None,
    dt: float = DT,
) -> FrameContext:
    """Frame 0 of a one-frame motion: the given targets (zeros and identities by default), the soles'
    least heights ``clearance`` [m], every orientation task on at its configured cost."""
    tasks = retargeter.frame_tasks
    p, o = len(tasks.position_names), len(tasks.orientation_names)
    targets = StackedTargets(
        positions=np.zeros((1, p, 3)) if positions is None else positions[None],
        rotations=np.tile(np.eye(3), (1, o, 1, 1)) if rotations is None else rotations[None],
        orientation_cost=tasks.orientation_base_cost[None].copy(),
        clearance=np.array([clearance], dtype=float),
    )
    return FrameContext(t=0, targets=targets, start=start, dt=dt)


def directional_derivative(kinematics, model, q, value, direction, eps: float = 1e-6) -> np.ndarray:
    """Central difference of ``value()`` (read from ``kinematics``) along the tangent ``direction`` at ``q``."""
    kinematics.update(pin.integrate(model, q, eps * direction))
    plus = value()
    kinematics.update(pin.integrate(model, q, -eps * direction))
    minus = value()
    kinematics.update(q)
    return (plus - minus) / (2 * eps)


def objectives(task, kinematics, frame, nv: int) -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]:
    """(hessian, linear) of ``task``'s own ``add_objective`` and of the generic one ``Task`` builds
    from its error, Jacobian and cost, each added to zeros of size ``nv``."""
    from harmon.retarget.tasks import Task

    fast = np.zeros((nv, nv)), np.zeros(nv)
    slow = np.zeros((nv, nv)), np.zeros(nv)
    task.add_objective(*fast, kinematics, frame)
    Task.add_objective(task, *slow, kinematics, frame)
    return fast, slow


def bent_elbow(retargeter, degrees: float) -> np.ndarray:
    """Standing, the right elbow bent ``degrees`` (the upper arm and forearm cylinders meet past ~115)."""
    model = retargeter.model
    q = pin.neutral(model)
    q[2] = 0.95
    q[model.joints[model.getJointId(ELBOW)].idx_q] = np.radians(degrees)
    return q
