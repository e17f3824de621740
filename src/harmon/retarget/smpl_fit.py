"""Shape fitting with an SMPL model: the paper's way, solved exactly.

The SMPL body's shape ``beta`` and a global scale are fitted to the robot's T pose
(``fit_smpl_shape``); the motion's own poses are then replayed through the model with that shape
and scaled, giving a robot-sized human whose joints come from the same SMPL parameters.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from harmon.errors import InputError
from harmon.motion.canonical import canonicalize, detect_up_axis, up_axis_rotation
from harmon.motion.smpl import SmplModel
from harmon.retarget.shape_fit import ShapeFit, fit_smpl_shape
from harmon.robots.model import RobotModel
from harmon.skeleton import NUM_JOINTS
from harmon.types import HumanMotion


def fit_smpl_motion(human: HumanMotion, smpl_model: SmplModel | Path | str, robot: RobotModel) -> ShapeFit:
    """Refit a motion that carries SMPL parameters to the robot's shape and size."""
    if human.smpl is None:
        raise InputError(human.source or "motion", "has no SMPL parameters to refit (use an AMASS .npz)")
    model = smpl_model if isinstance(smpl_model, SmplModel) else SmplModel.load(smpl_model)
    j0, shapedirs = model.rest_joints_linear(canonical=True)
    j0 = j0 - j0[0]  # pelvis-relative
    shapedirs = shapedirs - shapedirs[:1]
    betas, scale, residual = fit_smpl_shape(j0[:NUM_JOINTS], shapedirs[:NUM_JOINTS], robot)
    params = human.smpl
    joints = model.joints(params.poses[:, : 3 * NUM_JOINTS], params.trans, betas)[:, :NUM_JOINTS] * scale
    up = detect_up_axis(joints) or "z"
    joints = canonicalize(joints @ up_axis_rotation(up).T)
    fitted = human.with_joints(joints)
    return ShapeFit(
        human=fitted,
        method="smpl",
        residual_cm=residual,
        scale=float(scale),
        betas=np.asarray(betas),
        details={"source_betas": params.betas.tolist()},
    )
