"""``--format csv``: the plain CSV of ``harmon execute``, one per clip, its columns in manifest.json."""

from __future__ import annotations

import json

import numpy as np

from tests.export_cases import POS_TOL, export, motion_folder, turning_wave


def test_rows_hold_the_motion_and_the_manifest_names_the_columns(tmp_path, robot):
    motion = turning_wave(fps=30.0)
    export(motion_folder(tmp_path / "wave", motion), tmp_path / "out", "csv")
    rows = np.loadtxt(tmp_path / "out" / "wave.csv", delimiter=",")
    layout = json.loads((tmp_path / "out" / "manifest.json").read_text())["layout"]
    assert layout["columns"][:7] == ["x", "y", "z", "qx", "qy", "qz", "qw"] and layout["quaternion"] == "xyzw"
    assert rows.shape == (motion.num_frames, len(layout["columns"]))
    assert np.abs(rows[:, :3] - motion.root_pos).max() <= POS_TOL
    assert np.abs(rows[:, 7:] - robot.reorder(motion)).max() <= POS_TOL
