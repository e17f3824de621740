"""A user's robot travels with its motion: motion.npz records the spec file and the model's hash, so
every later command (a fresh process) finds the same robot, and a changed spec is said in one line."""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from harmon.errors import InputError, UnknownNameError
from harmon.io.motion_file import read_robot_record, save_robot_motion
from harmon.robots import SpecError, load_robot
from harmon.robots.registry import SPEC_DIR
from harmon.robots.saved import open_motion
from harmon.robots.urdf import fourier_urdf


def user_spec(folder: Path, name: str = "my_gr1", edit=lambda text: text) -> Path:
    """The GR1T1 spec as a user's own robot named ``name``, its URDF given by path."""
    text = (SPEC_DIR / "gr1t1.toml").read_text().replace('name = "gr1t1"', f'name = "{name}"')
    text = text.replace(
        'description = "gr1t1_fourier_hand_6dof"', f'urdf = "{fourier_urdf("gr1t1_fourier_hand_6dof")}"'
    )
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "spec.toml"
    path.write_text(edit(text))
    return path


def standing_motion(robot, frames: int = 20):
    q = np.zeros((frames, len(robot.joint_names)))
    return robot.make_motion(20.0, q, np.tile([0.0, 0.0, 0.923], (frames, 1)), np.tile([1.0, 0, 0, 0], (frames, 1)))


def harmon(*args: str) -> subprocess.CompletedProcess:
    """``harmon ARGS`` in a fresh process: nothing of this process's robots is known there."""
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    return subprocess.run(
        [sys.executable, "-m", "harmon", *args], capture_output=True, text=True, env=env, timeout=600, check=False
    )


@pytest.mark.slow
def test_a_users_robot_goes_from_generate_to_check_render_execute_and_view_in_fresh_processes(tmp_path):
    spec = user_spec(tmp_path / "robot")
    run = tmp_path / "run"
    done = harmon("generate", "a person waves", "--robot", str(spec), "--out", str(run), "--no-render")
    assert done.returncode == 0, done.stderr
    assert read_robot_record(run).spec == str(spec.resolve())
    checked = harmon("check", str(run), "--no-collisions")
    assert checked.returncode in (0, 1), checked.stderr  # 1: a metric failed; the robot was found
    assert "on my_gr1" in checked.stdout and "error" not in checked.stderr
    rendered = harmon("render", str(run), "--out", str(run), "--no-video", "--frames", "1", "--size", "64")
    assert rendered.returncode == 0, rendered.stderr
    assert json.loads((run / "render.json").read_text())["robot"] == "my_gr1"
    executed = harmon("execute", str(run), "--out", str(tmp_path / "x"))
    assert executed.returncode == 0, executed.stderr
    assert json.loads((tmp_path / "x" / "execute" / "report.json").read_text())["robot"] == "my_gr1"
    viewed = harmon("view", str(run), "--export", str(tmp_path / "page.html"))
    assert viewed.returncode == 0 and (tmp_path / "page.html").stat().st_size > 10_000, viewed.stderr


def test_the_motion_records_its_spec_and_hash_and_opens_with_that_robot(tmp_path):
    robot = load_robot(str(user_spec(tmp_path / "robot")))
    save_robot_motion(standing_motion(robot), tmp_path / "motion.npz", robot.record)
    record = read_robot_record(tmp_path)
    assert record is not None and record.spec == str(robot.spec.spec_file) and record.hash == robot.identity
    saved = open_motion(tmp_path)
    assert saved.robot is robot and saved.path == tmp_path / "motion.npz"
    builtin = load_robot("gr1t1")
    assert builtin.record.spec == "" and builtin.reference == "gr1t1"


def test_a_changed_spec_is_one_warning_and_the_robot_as_it_is_now(tmp_path, caplog):
    spec = user_spec(tmp_path / "robot")
    robot = load_robot(str(spec))
    save_robot_motion(standing_motion(robot), tmp_path / "motion.npz", robot.record)
    spec.write_text(spec.read_text().replace("finger_velocity = 6.0", "finger_velocity = 5.0"))
    with caplog.at_level(logging.WARNING, logger="harmon.robots.saved"):
        saved = open_motion(tmp_path)
    [warning] = [r.getMessage() for r in caplog.records]
    assert robot.identity in warning and saved.robot.identity in warning and str(spec.resolve()) in warning
    assert "\n" not in warning and saved.robot.spec.default_finger_velocity == 5.0


def test_a_motion_is_refused_by_a_robot_of_another_name_or_other_joints(tmp_path):
    robot = load_robot(str(user_spec(tmp_path / "robot")))
    save_robot_motion(standing_motion(robot), tmp_path / "motion.npz", robot.record)
    with pytest.raises(SpecError, match="is 'gr1t1', but .* is for robot 'my_gr1'"):
        open_motion(tmp_path, "gr1t1")
    short = standing_motion(robot)
    object.__setattr__(short, "joint_names", short.joint_names[:-1])
    object.__setattr__(short, "joint_pos", short.joint_pos[:, :-1])
    (tmp_path / "short").mkdir()
    save_robot_motion(short, tmp_path / "short" / "motion.npz", robot.record)
    with pytest.raises(InputError, match="joints do not match robot 'my_gr1'.*missing"):
        open_motion(tmp_path / "short", str(robot.spec.spec_file))


def test_a_gone_spec_or_an_unrecorded_users_robot_is_one_line_naming_what_to_give(tmp_path):
    spec = user_spec(tmp_path / "robot")
    robot = load_robot(str(spec))
    save_robot_motion(standing_motion(robot), tmp_path / "motion.npz", robot.record)
    spec.unlink()
    with pytest.raises(SpecError, match="is gone; give --robot PATH/spec.toml") as info:
        open_motion(tmp_path)
    assert "\n" not in str(info.value)
    bare = tmp_path / "bare"
    bare.mkdir()
    save_robot_motion(standing_motion(robot), bare / "motion.npz")  # another tool's file: no record
    with pytest.raises(UnknownNameError, match="my_gr1.*spec.toml"):
        open_motion(bare)
    (bare / "report.json").write_text(json.dumps({"robot_spec": str(tmp_path / "nowhere.toml")}))
    with pytest.raises(SpecError, match="is gone"):
        open_motion(bare)  # a folder from before motions recorded their spec: report.json names it


def test_check_and_render_take_the_robot_from_the_motion_in_a_fresh_process(tmp_path):
    spec = user_spec(tmp_path / "robot")
    robot = load_robot(str(spec))
    (tmp_path / "run").mkdir()
    save_robot_motion(standing_motion(robot), tmp_path / "run" / "motion.npz")  # another tool's: no record
    bare = harmon("check", str(tmp_path / "run"), "--no-collisions")
    assert bare.returncode == 2 and "unknown robot 'my_gr1'" in bare.stderr  # nothing recorded, not built in
    given = harmon("check", str(tmp_path / "run"), "--no-collisions", "--robot", str(spec))
    assert given.returncode in (0, 1) and "on my_gr1" in given.stdout, given.stderr


def test_no_stage_looks_a_robot_up_by_name():
    """Only the commands, the robot loaders and the worker processes of eval and of batches (retarget,
    export; once each) resolve a robot; every stage receives the loaded model."""
    src = Path(__file__).resolve().parents[1] / "src" / "harmon"
    allowed = {"robots/registry.py", "robots/model.py", "robots/saved.py", "evaluate/runner.py", "batch/executor.py"}
    found = [
        f"{p.relative_to(src)}:{i}"
        for p in src.rglob("*.py")
        if p.relative_to(src).parts[0] != "commands" and str(p.relative_to(src)) not in allowed
        for i, line in enumerate(p.read_text().splitlines(), 1)
        if "load_robot(" in line or "get_spec(" in line
    ]
    assert found == [], found
