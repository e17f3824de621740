"""The self-collision model: which pairs it checks, and what it says of one configuration (penetration,
signed distances with witness points and normals) for quality, execution and the IK's collision limit."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from harmon.robots import load_robot
from harmon.robots.self_collision import self_collision_model
from tests.robot_motions import standing_joints

ROBOT = load_robot("gr1t1")


def _pose(**angles: float) -> np.ndarray:
    """Full-model configuration of the GR1 standing, with ``angles`` [rad] by joint."""
    q = standing_joints(1)[0]
    for joint, value in angles.items():
        q[ROBOT.index(joint)] = value
    return ROBOT.to_q(np.array([0.0, 0.0, 0.95]), np.array([1.0, 0.0, 0.0, 0.0]), q)


ARM_IN_TORSO = _pose(  # the right forearm swung across into the chest
    right_shoulder_pitch_joint=-1.4,
    right_shoulder_yaw_joint=1.6,
    right_shoulder_roll_joint=0.57,
    right_elbow_pitch_joint=-1.8,
)


def test_adjacent_links_one_hands_links_and_the_specs_ignored_pairs_are_never_checked():
    model = self_collision_model(ROBOT)
    parents = ROBOT.model.parents
    for a, b in model.pair_index[model.active]:
        ja, jb = int(model.joints[a]), int(model.joints[b])
        assert ja != jb and parents[ja] != jb and parents[jb] != ja
        assert not (model.parts[a] == model.parts[b] and model.parts[a].endswith("_hand"))
    qinglong = self_collision_model(load_robot("qinglong"))
    ignored = {frozenset(p) for p in qinglong.robot.spec.collisions.ignore}
    assert qinglong.excluded["ignored_by_spec"] > 0
    assert not any(frozenset((qinglong.links[a], qinglong.links[b])) in ignored for a, b in qinglong.pair_index)


def test_a_forearm_in_the_chest_is_a_negative_distance_as_deep_as_the_contact():
    model = self_collision_model(ROBOT)
    hit, depth = model.collide(ARM_IN_TORSO, model.active)
    close = model.distances(ARM_IN_TORSO, within=0.0)
    assert {d.pair for d in close} == set(np.flatnonzero(hit))  # penetrating = colliding
    worst = close[0]
    assert worst.links == ("torso_link", "right_hand_yaw_link") and worst.distance < -0.1  # [m] 11 cm deep
    assert worst.distance == pytest.approx(-depth[worst.pair], abs=1e-4)
    assert [ROBOT.model.names[j] for j in worst.joints] == ["waist_roll_joint", "right_wrist_yaw_joint"]
    assert model.collides(ARM_IN_TORSO, [worst.pair])


def test_distances_carry_witness_points_and_the_normal_and_skip_pairs_beyond_the_margin():
    model = self_collision_model(ROBOT)
    standing = _pose()
    close = model.distances(standing, within=0.05)
    pin.forwardKinematics(ROBOT.model, ROBOT.data, standing)
    pin.updateGeometryPlacements(ROBOT.model, ROBOT.data, model.geom, model.data)
    exact = {int(k): pin.computeDistance(model.geom, model.data, int(k)).min_distance for k in model.active}
    assert {d.pair for d in close} == {k for k, v in exact.items() if v < 0.05}  # the sphere test drops none
    assert [d.distance for d in close] == sorted(d.distance for d in close)
    hands = [k for k in model.active if {model.parts[i] for i in model.pair_index[k]} == {"left_hand", "right_hand"}]
    apart = model.distances(standing, within=1.0, pairs=hands)[0]
    assert 0.3 < apart.distance < 0.5  # [m] the hands hang on both sides of the body
    gap = apart.points[1] - apart.points[0]
    assert np.linalg.norm(gap) == pytest.approx(apart.distance, abs=1e-9)
    assert np.allclose(gap, apart.distance * apart.normal, atol=1e-6)
    assert apart.normal[1] < -0.99  # from the left hand towards the right: -y
