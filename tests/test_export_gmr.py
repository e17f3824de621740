"""``--format gmr``: the GMR pickle of ``harmon execute``, one per clip, at the motion's rate or ``--fps``."""

from __future__ import annotations

import pickle

import numpy as np

from tests.export_cases import POS_TOL, ROT_TOL, export, harmon_bodies, motion_folder, rotation_error, turning_wave


def test_the_pickle_rebuilds_the_motion_and_its_root_relative_links(tmp_path, robot):
    motion = turning_wave(fps=30.0)
    export(motion_folder(tmp_path / "wave", motion), tmp_path / "out", "gmr")
    with open(tmp_path / "out" / "wave.pkl", "rb") as fh:
        data = pickle.load(fh)
    assert data["fps"] == 30.0 and len(data["dof_pos"]) == motion.num_frames
    wxyz = data["root_rot"][:, [3, 0, 1, 2]]
    assert np.abs(data["dof_pos"] - robot.reorder(motion)).max() <= POS_TOL
    links = data["link_body_list"]
    pos, rot = harmon_bodies(robot, data["root_pos"], wxyz, data["dof_pos"], robot.joint_names, links)
    ref_pos, ref_rot = robot.motion_frames(motion, links)
    assert np.abs(pos - ref_pos).max() <= POS_TOL and rotation_error(rot, ref_rot).max() <= ROT_TOL


def test_fps_resamples_the_pickle(tmp_path):
    export(motion_folder(tmp_path / "wave", turning_wave(fps=30.0)), tmp_path / "out", "gmr", fps=50.0)
    with open(tmp_path / "out" / "wave.pkl", "rb") as fh:
        data = pickle.load(fh)
    assert data["fps"] == 50.0 and len(data["root_pos"]) == 101
