"""Body poses and velocities from MuJoCo's forward kinematics, bodies in MuJoCo's model order."""

from __future__ import annotations

import re

import mujoco
import numpy as np
import pytest

from harmon.export.kinematics import KinematicModel, kinematic_model
from harmon.export.resample import resample
from harmon.export.trajectory import build_trajectory
from harmon.robots import load_robot
from tests.export_cases import assert_bodies_match, assert_unit_and_continuous, fd, turning_wave

# the bodies of mjlab's own G1 (asset_zoo/robots/unitree_g1/xmls/g1.xml), in its order
MJLAB_G1_BODIES = (
    "pelvis",
    *(f"left_{j}_link" for j in ("hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll")),
    *(f"right_{j}_link" for j in ("hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll")),
    "waist_yaw_link",
    "waist_roll_link",
    "torso_link",
    *(f"left_{j}_link" for j in ("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow")),
    *(f"left_wrist_{j}_link" for j in ("roll", "pitch", "yaw")),
    *(f"right_{j}_link" for j in ("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow")),
    *(f"right_wrist_{j}_link" for j in ("roll", "pitch", "yaw")),
)


def _default_mujoco_bodies(urdf_text: str, root: str) -> tuple[str, ...]:
    """Bodies of the URDF compiled by MuJoCo with its own defaults (meshes and all), a free joint on the root."""
    spec = mujoco.MjSpec.from_string(re.sub(r"<mujoco>.*?</mujoco>", "", urdf_text, flags=re.S))
    spec.body(root).add_freejoint()
    model = spec.compile()
    return tuple(model.body(b).name for b in range(1, model.nbody))


@pytest.mark.parametrize("merge_fixed", [True, False])
def test_body_poses_equal_harmon_forward_kinematics(robot, merge_fixed):
    motion = turning_wave()
    traj = build_trajectory(motion, robot, 50.0, merge_fixed=merge_fixed)
    assert_bodies_match(
        robot, traj.root_pos, traj.root_quat, traj.joint_pos, traj.joint_names, traj.body_names,
        traj.body_pos, traj.body_quat,
    )  # fmt: skip
    assert_unit_and_continuous(traj.body_quat)


def test_merged_bodies_are_mujocos_own_model_order(robot):
    bodies = kinematic_model(robot).body_names
    assert bodies[0] == robot.spec.root_frame
    assert bodies == _default_mujoco_bodies(robot.urdf_text, robot.spec.root_frame)


def test_all_links_keep_the_render_models_order(robot):
    from harmon.robots.mujoco_model import build_model

    render = build_model(robot, scene=False, colored=False)
    assert kinematic_model(robot, merge_fixed=False).body_names == tuple(
        render.body(b).name for b in range(1, render.nbody)
    )


def test_a_g1_has_the_bodies_of_mjlabs_own_g1(g1_body_spec):
    robot = load_robot(str(g1_body_spec))
    assert kinematic_model(robot).body_names == MJLAB_G1_BODIES
    assert len(kinematic_model(robot, merge_fixed=False).body_names) > len(MJLAB_G1_BODIES)  # fixed links kept


def test_body_velocities_are_mujocos_frame_velocities(robot):
    model = KinematicModel(robot)
    rng = np.random.default_rng(3)
    qpos = np.tile(model.model.qpos0, (4, 1))
    qpos[:, model.qpos_adr] = rng.uniform(-0.5, 0.5, (4, len(model.joint_names)))
    qvel = rng.normal(size=(4, model.model.nv))
    states = model.body_states(qpos, qvel)
    data = mujoco.MjData(model.model)
    for k in range(4):
        data.qpos[:], data.qvel[:] = qpos[k], qvel[k]
        mujoco.mj_forward(model.model, data)
        for b in (1, 7, model.model.nbody - 1):
            v = np.zeros(6)
            mujoco.mj_objectVelocity(model.model, data, mujoco.mjtObj.mjOBJ_XBODY, b, v, 0)
            assert np.allclose(states.ang_vel[k, b - 1], v[:3], atol=1e-9)
            assert np.allclose(states.lin_vel[k, b - 1], v[3:], atol=1e-9)


def test_velocities_are_finite_differences_of_the_exported_states(robot):
    motion = turning_wave()
    traj = build_trajectory(motion, robot, 50.0)
    assert np.abs(traj.joint_vel - fd(traj.joint_pos, 50.0)).max() < 1e-9
    assert np.abs(traj.root_lin_vel - fd(traj.root_pos, 50.0)).max() < 1e-9
    # body velocities are the joint-space velocities mapped through MuJoCo: they agree with
    # differences of the body positions to second order in the frame period
    gap = np.linalg.norm(traj.body_lin_vel - fd(traj.body_pos, 50.0), axis=-1)
    assert np.percentile(gap[1:-1], 99) < 0.02  # [m/s]
    assert traj.root_ang_vel.shape == (traj.num_frames, 3)
    assert np.allclose(traj.body_ang_vel[:, 0], traj.root_ang_vel, atol=1e-9)


def test_resampling_precedes_the_kinematics(robot):
    motion = turning_wave(fps=30.0)
    traj = build_trajectory(motion, robot, 50.0)
    assert traj.num_frames == resample(motion, 50.0).num_frames == 101
    assert traj.fps == 50.0
