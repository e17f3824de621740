"""How well the human body fits the robot's T pose: the retargeter's shape fit, run on a typical adult.

``harmon retarget`` fits every motion to the robot with :func:`harmon.retarget.shape_fit.fit_segments`
and writes the T-pose residual per joint pair (SMPL joint and its robot frame) into
``report.json``. That residual hardly depends on the motion: the fit gives the human the robot's
bone lengths, so what remains is how far the robot's frames lie from a human layout (a chest frame
far below the shoulders, knees not under the hips). Run here on the composer's rest body (1.72 m),
it tells the user before any motion which frames in ``[retarget.frames]`` to look at.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.robots.model import RobotModel
from harmon.skeleton import PARENTS

RESIDUAL_LIMIT = 0.05  # [m] a joint pair whose T-pose residual exceeds this is reported
REFERENCE_FPS = 30.0  # [Hz] of the one-frame reference motion (the fit does not use it)


@dataclass(frozen=True)
class PairResidual:
    """One SMPL joint whose fitted T-pose position misses its robot frame by more than the limit."""

    joint: str  # SMPL joint name
    frame: str  # the robot frame it is matched to (``retarget.frames``)
    residual: float  # [m]


def reference_human():
    """A one-frame HumanMotion of the composer's rest body (a T pose, 1.72 m)."""
    from harmon.motion.generators.composer.body import Body
    from harmon.types import HumanMotion

    offsets = Body().offsets  # (22, 3) [m] child minus parent
    joints = np.zeros_like(offsets)
    for j in range(1, len(PARENTS)):
        joints[j] = joints[PARENTS[j]] + offsets[j]
    joints[:, 2] -= joints[:, 2].min()  # feet on the floor
    return HumanMotion(joints[None], REFERENCE_FPS, source="reference body")


def fit_residuals(robot: RobotModel) -> dict[str, float]:
    """SMPL joint -> [m] T-pose residual of the retargeter's segment fit of the reference body."""
    from harmon.retarget.shape_fit import fit_segments

    fit = fit_segments(reference_human(), robot)
    return {joint: cm / 100.0 for joint, cm in fit.residual_cm.items()}


def large_residuals(robot: RobotModel, limit: float = RESIDUAL_LIMIT) -> list[PairResidual]:
    """The joint pairs whose T-pose residual exceeds ``limit`` [m], largest first."""
    frames = robot.spec.retarget_frames
    out = [PairResidual(j, frames[j], r) for j, r in fit_residuals(robot).items() if r > limit]
    return sorted(out, key=lambda p: -p.residual)
