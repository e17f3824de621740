"""``--format beyondmimic`` / ``unitree-csv``: root xyz, root quaternion xyzw, joints; no header; 30 fps."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from harmon.export.beyondmimic import JOINTS_FILE
from tests.export_cases import (
    POS_TOL,
    ROT_TOL,
    assert_unit_and_continuous,
    export,
    flipped_signs,
    harmon_bodies,
    motion_folder,
    rotation_error,
    turning_wave,
)


def test_rows_are_root_position_xyzw_quaternion_then_joints_at_30_fps(tmp_path, robot):
    motion = turning_wave(fps=30.0)
    result = export(motion_folder(tmp_path / "wave", flipped_signs(motion)), tmp_path / "out", "beyondmimic")
    rows = np.loadtxt(tmp_path / "out" / "wave.csv", delimiter=",")
    names = (tmp_path / "out" / JOINTS_FILE).read_text().split()
    assert rows.shape == (motion.num_frames, 7 + len(names)) and tuple(names) == robot.joint_names
    assert result.clips[0].fps == 30.0 and JOINTS_FILE in result.extras
    assert np.abs(rows[:, :3] - motion.root_pos).max() <= POS_TOL
    assert np.abs(rows[:, 7:] - robot.reorder(motion)).max() <= POS_TOL
    quat_wxyz = rows[:, [6, 3, 4, 5]]
    angle = (Rotation.from_quat(rows[:, 3:7]) * Rotation.from_quat(motion.root_quat[:, [1, 2, 3, 0]]).inv()).magnitude()
    assert angle.max() <= 1e-5
    assert_unit_and_continuous(quat_wxyz)  # the flipped input signs were made continuous
    links = ["right_hand_roll_link", "left_foot_roll_link", "head_pitch_link"]
    pos, rot = harmon_bodies(robot, rows[:, :3], quat_wxyz, rows[:, 7:], names, links)
    ref_pos, ref_rot = robot.motion_frames(motion, links)
    assert np.abs(pos - ref_pos).max() <= POS_TOL and rotation_error(rot, ref_rot).max() <= ROT_TOL


def test_unitree_csv_is_the_same_format_at_another_rate(tmp_path):
    motion = turning_wave(fps=50.0)
    export(motion_folder(tmp_path / "wave", motion), tmp_path / "out", "unitree-csv", fps=60.0)
    rows = np.loadtxt(tmp_path / "out" / "wave.csv", delimiter=",")
    assert len(rows) == 121  # 2 s at 60 fps, both ends included
    first = (tmp_path / "out" / "wave.csv").read_text().splitlines()[0]
    assert first.split(",")[0].replace(".", "").replace("-", "").isdigit()  # no header
