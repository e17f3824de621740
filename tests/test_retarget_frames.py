"""Frame placements and Jacobians of the IK, all frames from one kinematics pass, against Pinocchio
and finite differences."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from harmon.retarget.retarget import get_retargeter


def test_frame_jacobians_match_pinocchio_and_finite_differences(robot):
    retargeter = get_retargeter(robot)
    kin, model = retargeter.kinematics, retargeter.model
    rng = np.random.default_rng(0)
    q = pin.neutral(model)
    q[7:] = rng.uniform(-0.5, 0.5, size=model.nq - 7)
    q[:3] = [0.3, -0.1, 0.9]
    q[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(0.1, -0.2, 0.7)).coeffs()
    kin.update(q)
    linear, angular = kin.jacobians()
    data = model.createData()
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    for k, fid in enumerate(kin.ids):
        ref = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
        assert np.allclose(linear[k], ref[:3], atol=1e-10) and np.allclose(angular[k], ref[3:], atol=1e-10)
        assert np.allclose(kin.pos[k], data.oMf[fid].translation)
    direction = rng.normal(size=model.nv)
    eps = 1e-6
    pos0 = kin.pos.copy()
    kin.update(pin.integrate(model, q, eps * direction))
    moved = (kin.pos - pos0) / eps  # (F, 3) [m] per unit step
    assert np.allclose(moved, linear @ direction, atol=1e-4)
