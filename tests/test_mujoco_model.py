"""The MuJoCo model matches the Pinocchio model, colours the arms by side and stands on the floor."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError, UnknownNameError
from harmon.robots.mujoco_model import (
    BODY_RGBA,
    COLLISION_GROUP,
    FREE_JOINT,
    LEFT_RGBA,
    RIGHT_RGBA,
    VISUAL_GROUP,
    build_mjspec,
    joint_qpos_addresses,
    mujoco,
    qpos_from_motion,
    read_stl,
    triangle_targets,
)

STAND_Z = 0.923  # [m] base_link height with the soles on the floor (0.868 + 0.055)


@pytest.fixture(scope="module")
def mjmodel(robot):
    return build_mjspec(robot).compile()


def _standing(robot, frames: int = 1):
    q = np.zeros((frames, len(robot.joint_names)))
    return robot.make_motion(30.0, q, np.tile([0.0, 0.0, STAND_Z], (frames, 1)), np.tile([1.0, 0, 0, 0], (frames, 1)))


def _random_motion(robot, frames: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    q = rng.uniform(robot.lower, robot.upper, size=(frames, len(robot.joint_names)))
    root = rng.normal(size=(frames, 3)) * [1.0, 1.0, 0.1] + [0, 0, 1]
    quat = rng.normal(size=(frames, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    return robot.make_motion(30.0, q, root, quat)


def test_every_robot_joint_is_a_hinge_after_a_free_root(robot, mjmodel):
    assert mjmodel.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert mjmodel.joint(0).name == FREE_JOINT
    assert mjmodel.body(mjmodel.jnt_bodyid[0]).name == robot.spec.root_frame
    addr = joint_qpos_addresses(mjmodel, robot.joint_names)
    assert len(set(addr.tolist())) == len(robot.joint_names) == 54
    assert mjmodel.nq == 7 + 54


def test_unknown_joint_is_named(mjmodel):
    with pytest.raises(UnknownNameError, match="no_such_joint"):
        joint_qpos_addresses(mjmodel, ("no_such_joint",))


def test_mimic_joints_import_as_equality_constraints(robot, mjmodel):
    assert mjmodel.neq == len(robot.mimic)


def test_link_positions_match_pinocchio_to_the_micrometre(robot, mjmodel):
    motion = _random_motion(robot, 5)
    frames = [
        "left_hand_pitch_link",
        "right_hand_pitch_link",
        "head_pitch_link",
        "left_foot_roll_link",
        "R_index_tip_link",
        "L_thumb_tip_link",
    ]
    pin_pos, pin_rot = robot.motion_frames(motion, frames)
    data = mujoco.MjData(mjmodel)
    qpos = qpos_from_motion(mjmodel, motion, np.arange(5))
    assert qpos.shape == (5, mjmodel.nq)
    for t in range(5):
        data.qpos[:] = qpos[t]
        mujoco.mj_kinematics(mjmodel, data)
        for k, name in enumerate(frames):
            body = mjmodel.body(name).id
            assert np.linalg.norm(data.xpos[body] - pin_pos[t, k]) < 1e-6
            assert np.abs(data.xmat[body].reshape(3, 3) - pin_rot[t, k]).max() < 1e-6


def test_qpos_of_one_frame_is_a_vector(robot, mjmodel):
    motion = _random_motion(robot, 3)
    q = qpos_from_motion(mjmodel, motion, 2)
    assert q.shape == (mjmodel.nq,)
    assert np.allclose(q[:3], motion.root_pos[2]) and np.allclose(q[3:7], motion.root_quat[2])
    with pytest.raises(InputError):
        qpos_from_motion(mjmodel, motion, 3)


def _visual_geoms(mjmodel, body: str) -> list[int]:
    bid = mjmodel.body(body).id
    geoms = [g for g in range(mjmodel.ngeom) if mjmodel.geom_bodyid[g] == bid and mjmodel.geom_group[g] == VISUAL_GROUP]
    assert geoms, body
    return geoms


@pytest.mark.parametrize(
    ("body", "rgba"),
    [
        ("left_upper_arm_pitch_link", LEFT_RGBA),
        ("left_hand_pitch_link", LEFT_RGBA),
        ("L_index_intermediate_link", LEFT_RGBA),
        ("right_lower_arm_pitch_link", RIGHT_RGBA),
        ("R_thumb_distal_link", RIGHT_RGBA),
        ("torso_link", BODY_RGBA),
        ("head_pitch_link", BODY_RGBA),
        ("left_thigh_pitch_link", BODY_RGBA),
    ],
)
def test_left_arm_red_right_arm_green_rest_grey(mjmodel, body, rgba):
    for g in _visual_geoms(mjmodel, body):
        assert np.allclose(mjmodel.geom_rgba[g], rgba, atol=1e-6)


def test_uncoloured_model_keeps_the_urdf_colours(robot):
    model = build_mjspec(robot, colored=False, scene=False).compile()
    visual = model.geom_rgba[model.geom_group == VISUAL_GROUP]
    assert not np.any(np.all(np.isclose(visual, LEFT_RGBA), axis=1))
    assert not np.any(np.all(np.isclose(visual, RIGHT_RGBA), axis=1))
    assert np.any(np.all(np.isclose(visual, [0.753, 0.753, 0.753, 1.0], atol=1e-3), axis=1))
    assert "floor" not in [model.geom(g).name for g in range(model.ngeom)]


def test_collision_primitives_collide_and_visual_meshes_do_not(mjmodel):
    visual = mjmodel.geom_group == VISUAL_GROUP
    collision = mjmodel.geom_group == COLLISION_GROUP
    assert visual.sum() > 50 and collision.sum() > 20
    assert np.all(mjmodel.geom_contype[visual] == 0) and np.all(mjmodel.geom_conaffinity[visual] == 0)
    assert np.all(mjmodel.geom_contype[collision] == 1)
    names = [mjmodel.body(mjmodel.geom_bodyid[g]).name for g in np.flatnonzero(collision)]
    meshes = mjmodel.geom_type[collision] == mujoco.mjtGeom.mjGEOM_MESH
    assert all(n[:2] in ("L_", "R_") for n, m in zip(names, meshes, strict=True) if m)  # only the hands
    floor = mjmodel.geom("floor")
    assert floor.type == mujoco.mjtGeom.mjGEOM_PLANE and floor.pos[2] == 0.0


def test_standing_robot_soles_touch_the_floor(robot, mjmodel):
    data = mujoco.MjData(mjmodel)
    data.qpos[:] = qpos_from_motion(mjmodel, _standing(robot), 0)
    mujoco.mj_kinematics(mjmodel, data)
    lowest = []
    for name in robot.spec.foot_frames:
        body = mjmodel.body(name).id
        geoms = [
            g for g in range(mjmodel.ngeom) if mjmodel.geom_bodyid[g] == body and mjmodel.geom_group[g] == VISUAL_GROUP
        ]
        for g in geoms:
            mesh = mjmodel.geom_dataid[g]
            start, count = mjmodel.mesh_vertadr[mesh], mjmodel.mesh_vertnum[mesh]
            vert = mjmodel.mesh_vert[start : start + count] @ data.geom_xmat[g].reshape(3, 3).T + data.geom_xpos[g]
            lowest.append(vert[:, 2].min())
    assert abs(min(lowest)) < 0.015  # sole within 1.5 cm of z = 0


def test_meshes_fit_the_triangle_budget_and_none_vanishes(robot):
    model = build_mjspec(robot, triangles=60_000, scene=False).compile()
    assert 50_000 < model.mesh_facenum.sum() < 70_000  # from ~680k
    assert model.mesh_facenum.min() >= 300


def test_triangle_targets_follow_area_within_bounds():
    counts = np.array([10_000, 10_000, 500])
    areas = np.array([1.0, 3.0, 0.001])
    kept = triangle_targets(counts, areas, budget=4_000, floor=300)
    assert kept[2] == 300 and kept[1] > 2.5 * kept[0]
    assert abs(kept.sum() - 4_000) < 50
    assert np.array_equal(triangle_targets(counts, areas, budget=50_000), counts)


def test_a_truncated_stl_is_an_input_error(tmp_path):
    bad = tmp_path / "bad.stl"
    bad.write_bytes(b"\0" * 80 + (10).to_bytes(4, "little") + b"\0" * 30)
    with pytest.raises(InputError, match="binary STL"):
        read_stl(bad)
