"""Leg chains in numpy: placements and Jacobians as Pinocchio has them, for all frames at once."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from harmon.dynamics.body import body_of
from harmon.dynamics.chain import evaluate
from harmon.dynamics.legs import legs_of


def _configurations(model: pin.Model, count: int) -> np.ndarray:
    bounded = model.copy()
    bounded.lowerPositionLimit[:3] = -1.0
    bounded.upperPositionLimit[:3] = 1.0
    np.random.seed(0)
    return np.array([pin.randomConfiguration(bounded) for _ in range(count)])


def test_feet_and_jacobians_match_pinocchio(robot):
    body = body_of(robot)
    data = body.model.createData()
    q = _configurations(body.model, 8)
    for frame, chain in zip(robot.spec.foot_frames, legs_of(body).chains, strict=True):
        state = evaluate(chain, q)
        fid = body.frame_id(frame)
        for t in range(len(q)):
            pin.framesForwardKinematics(body.model, data, q[t])
            assert np.allclose(data.oMf[fid].translation, state.tip_pos[t], atol=1e-12)
            assert np.allclose(data.oMf[fid].rotation, state.tip_rot[t], atol=1e-12)
            jac = pin.computeFrameJacobian(body.model, data, q[t], fid, pin.LOCAL_WORLD_ALIGNED)
            assert np.allclose(jac[:, chain.q_index - 1], state.jacobian()[t], atol=1e-12)


def test_the_legs_bodies_add_up_to_the_centre_of_mass(robot):
    body = body_of(robot)
    data = body.model.createData()
    q = _configurations(body.model, 4)
    legs = legs_of(body)
    for t in range(len(q)):
        pin.centerOfMass(body.model, data, q[t], True)
        for joint_chain in legs.chains:
            state = evaluate(joint_chain, q[t : t + 1])
            for k, index in enumerate(joint_chain.q_index):
                joint = next(j for j in range(1, body.model.njoints) if body.model.joints[j].idx_q == index)
                if joint_chain.mass[k] > 0:
                    world = data.oMi[joint].act(body.model.inertias[joint].lever)
                    assert np.allclose(world, state.body_com[0, k], atol=1e-12)
