"""AMASS input with an SMPL model: the body shape is refitted to the robot, then retargeted."""

from __future__ import annotations

import json

import numpy as np

from harmon.cli import main
from harmon.io.motion_file import load_robot_motion
from harmon.robots import load_robot
from tests.human_body import write_amass, write_smpl_model


def test_amass_with_smpl_model_fits_shape_and_keeps_the_motion(tmp_path, capsys):
    model = tmp_path / "smpl.npz"
    write_smpl_model(model)
    motion_file = write_amass(tmp_path / "walk.npz")
    out = tmp_path / "out"
    code = main(["retarget", str(motion_file), "--out", str(out), "--smpl-model", str(model)])
    assert code == 0, capsys.readouterr().err
    report = json.loads((out / "report.json").read_text())
    fit = report["retarget"]["shape_fit"]
    assert fit["method"] == "smpl" and len(fit["betas"]) == 10
    assert set(fit["residual_cm"]) >= {"l_wrist", "r_ankle", "head"}
    assert fit["residual_mean_cm"] < 8.0
    motion = load_robot_motion(out)
    assert motion.root_pos[-1, 0] > 1.0  # walked forward ~1.5 m scaled to the robot
    robot = load_robot("gr1t1")
    pos, _ = robot.motion_frames(
        motion, ["right_end_effector_link", "right_upper_arm_pitch_link", "left_end_effector_link"]
    )
    assert pos[0, 0, 2] > pos[0, 1, 2] - 0.1  # right arm starts out to the side (T pose)
    assert pos[-1, 0, 2] < pos[-1, 1, 2] - 0.3  # and ends hanging down


def test_amass_without_a_model_says_what_it_needs(tmp_path, capsys):
    motion_file = write_amass(tmp_path / "walk.npz")
    code = main(["retarget", str(motion_file), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and "--smpl-model" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()
    assert np.load(motion_file)["poses"].shape[1] == 156
