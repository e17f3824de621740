"""The viewer's robot: every visual mesh, coloured like the renders, posed like MuJoCo poses it."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.view.bodies import RobotBodies


@pytest.fixture(scope="module")
def bodies(robot):
    return RobotBodies(robot)


def test_arms_are_red_and_green_and_every_triangle_is_kept(bodies):
    colour = {m.name: m.rgb for m in bodies.meshes}
    r, g, b = colour["left_lower_arm_pitch_link"]
    assert r > 150 and g < 80 and b < 80
    r, g, b = colour["right_lower_arm_pitch_link"]
    assert g > 120 and r < 80 and b < 80
    assert max(colour["base_link"]) - min(colour["base_link"]) < 20  # the body is grey
    assert sum(len(m.faces) for m in bodies.meshes) == int(bodies.model.mesh_facenum.sum())
    assert all(m.faces.max() < len(m.vertices) for m in bodies.meshes)


def test_a_raised_arm_lifts_the_hand_mesh(robot, bodies):
    q = np.zeros((2, len(robot.joint_names)))
    q[1, robot.index("right_shoulder_pitch_joint")] = -2.8  # arm up
    motion = robot.make_motion(30.0, q, np.tile([0.3, 0.0, 0.923], (2, 1)), np.tile([1.0, 0, 0, 0], (2, 1)))
    poses = bodies.poses(motion)
    hand = [m.name for m in bodies.meshes].index("right_hand_pitch_link")
    assert poses.position[1, hand, 2] - poses.position[0, hand, 2] > 0.8  # [m] from the hip to above the head
    assert poses.position[0, 0] == pytest.approx([0.3, 0.0, 0.923])  # base_link at the root
    assert np.allclose(np.linalg.norm(poses.wxyz, axis=-1), 1.0)
