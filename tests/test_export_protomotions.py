"""``--format protomotions``: a ``.motion`` file (torch.save of RobotState fields), quaternions xyzw, contacts."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.export.kinematics import kinematic_model
from harmon.export.protomotions import contact_table
from harmon.export.trajectory import build_trajectory
from tests.export_cases import (
    assert_bodies_match,
    assert_unit_and_continuous,
    export,
    fd,
    motion_folder,
    turning_wave,
)
from tests.robot_motions import make_motion, smoothstep, standing_joints

torch = pytest.importorskip("torch", reason="the ProtoMotions export needs torch")

# the fields of ProtoMotions' RobotState that a reference motion fills
STATE_FIELDS = {"dof_pos", "dof_vel", "rigid_body_pos", "rigid_body_rot", "rigid_body_vel", "rigid_body_ang_vel"}


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    root = tmp_path_factory.mktemp("protomotions")
    motion = turning_wave(fps=30.0)
    result = export(motion_folder(root / "wave", motion), root / "out", "protomotions")
    return motion, result, torch.load(root / "out" / "wave.motion", weights_only=False)


def test_a_plain_dict_of_robot_state_fields_at_the_motions_rate(exported, robot):
    motion, result, data = exported
    assert set(data) == {*STATE_FIELDS, "rigid_body_contacts", "fps"}
    assert data["fps"] == 30 and isinstance(data["fps"], int)
    t, b = data["rigid_body_pos"].shape[:2]
    assert t == motion.num_frames and b == len(kinematic_model(robot).body_names)
    assert data["rigid_body_rot"].shape == (t, b, 4) and data["rigid_body_contacts"].dtype == torch.bool
    assert data["dof_pos"].shape == (t, len(kinematic_model(robot).joint_names))
    assert result.clips[0].files == ("wave.motion",)


def test_xyzw_bodies_rebuild_from_the_dofs_and_velocities_are_differences(exported, robot):
    _, _, data = exported
    model = kinematic_model(robot)
    pos = data["rigid_body_pos"].double().numpy()
    wxyz = data["rigid_body_rot"].double().numpy()[..., [3, 0, 1, 2]]
    dof = data["dof_pos"].double().numpy()
    assert_bodies_match(robot, pos[:, 0], wxyz[:, 0], dof, model.joint_names, model.body_names, pos, wxyz)
    assert_unit_and_continuous(wxyz)
    assert np.abs(data["dof_vel"].numpy() - fd(dof, 30.0)).max() < 1e-3
    gap = np.linalg.norm(data["rigid_body_vel"].numpy() - fd(pos, 30.0), axis=-1)
    assert np.percentile(gap[1:-1], 99) < 0.05  # [m/s]


def test_a_lifted_foot_loses_contact_and_the_standing_foot_keeps_it(robot):
    t = np.arange(60) / 30.0
    q = standing_joints(len(t))
    lift = smoothstep(t, 0.5, 0.9) * (1.0 - smoothstep(t, 1.3, 1.7))
    q[:, robot.index("left_hip_pitch_joint")] -= 0.6 * lift
    q[:, robot.index("left_knee_pitch_joint")] += 1.2 * lift
    motion = make_motion(q, fps=30.0)
    traj = build_trajectory(motion, robot, 30.0)
    table = contact_table(robot, motion, traj)
    left = traj.body_names.index("left_foot_roll_link")
    right = traj.body_names.index("right_foot_roll_link")
    assert table[:, right].all()
    assert table[:10, left].all() and not table[30:36, left].any()
    assert table.sum() == table[:, left].sum() + table[:, right].sum()  # only feet
