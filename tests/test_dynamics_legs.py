"""The legs solved under a moved pelvis: planted feet stay put, the centre of mass follows as predicted."""

from __future__ import annotations

import numpy as np

from harmon.dynamics.body import body_of
from harmon.dynamics.feet import FootPaths
from harmon.dynamics.filter import foot_placements
from harmon.dynamics.legs import com_sensitivity, legs_of, solve_legs
from harmon.dynamics.pelvis import centres_of_mass
from tests.dynamics_motions import held, pose


def _bent(robot):
    knees = {
        f"{s}_{j}": v
        for s in ("left", "right")
        for j, v in (("hip_pitch_joint", -0.3), ("knee_pitch_joint", 0.6), ("ankle_pitch_joint", -0.3))
    }
    motion = held(robot, pose(robot, **knees), frames=5)
    body = body_of(robot)
    return body, body.q(motion)


def test_moving_the_pelvis_three_centimetres_keeps_the_feet_within_a_millimetre(robot):
    body, q = _bent(robot)
    pos, rot = foot_placements(body, q)
    shift = np.array([0.03, 0.02, -0.01])
    solved = solve_legs(body, q, q[:, :3] + shift, FootPaths(pos, rot), np.arange(len(q)))
    assert np.abs(solved.q[:, :3] - (q[:, :3] + shift)).max() < 1e-12
    assert np.linalg.norm(solved.miss, axis=2).max() < 1e-3
    now, _ = foot_placements(body, solved.q)
    assert np.abs(now - pos).max() < 1e-3


def test_a_foot_out_of_reach_is_reported_as_missed(robot):
    body, q = _bent(robot)
    pos, rot = foot_placements(body, q)
    far = pos.copy()
    far[:, 0, 2] -= 0.3  # 30 cm below the floor: the straight leg cannot get there
    solved = solve_legs(body, q, q[:, :3], FootPaths(far, rot), np.arange(len(q)))
    assert np.linalg.norm(solved.miss[:, 0], axis=1).min() > 0.1
    assert np.linalg.norm(solved.miss[:, 1], axis=1).max() < 1e-3


def test_the_centre_of_mass_follows_the_pelvis_as_its_sensitivity_says(robot):
    body, q = _bent(robot)
    pos, rot = foot_placements(body, q)
    follow = com_sensitivity(body, q)
    legs = legs_of(body)
    assert 0.5 < np.trace(follow[0]) / 3 < 1.0  # the feet stay: the legs follow the pelvis only part way
    shift = np.array([0.005, -0.004, 0.003])  # [m]
    solved = solve_legs(body, q, q[:, :3] + shift, FootPaths(pos, rot), np.arange(len(q)))
    moved = centres_of_mass(body, solved.q) - centres_of_mass(body, q)
    assert np.abs(moved - follow @ shift).max() < 2e-4  # [m] first order, for 5 mm
    assert legs.rest_mass < legs.mass
