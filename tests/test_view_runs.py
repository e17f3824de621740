"""What the viewer reads from an output folder, and how the side panel shows it (escaped)."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from harmon.errors import InputError
from harmon.io.motion_file import save_robot_motion
from harmon.view.html import description_html, rounds_html, timeline_html
from harmon.view.runs import load_run, load_runs, timeline_from_plan


def _folder(robot, path, text="a person <b>waves</b>"):
    path.mkdir(parents=True)
    q = np.zeros((31, len(robot.joint_names)))
    q[:, robot.index("right_shoulder_pitch_joint")] = np.linspace(0, -1.5, 31)
    motion = robot.make_motion(30.0, q, np.tile([0, 0, 0.923], (31, 1)), np.tile([1.0, 0, 0, 0], (31, 1)), text=text)
    save_robot_motion(motion, path / "motion.npz")
    return path


def test_a_folder_with_plan_agents_and_human(robot, tmp_path):
    folder = _folder(robot, tmp_path / "run")
    np.save(folder / "human_motion.npy", np.zeros((31, 22, 3), np.float32))
    plan = {
        "plan": {
            "actions": [{"kind": "wave", "side": "right", "start": 0.2, "end": 0.9}],
            "head": [{"kind": "nod", "start": 0.1, "end": 0.5}],
        }
    }
    (folder / "plan.json").write_text(json.dumps(plan))
    (folder / "agents").mkdir()
    judge = {"result": {"robot_motion": "the <i>right</i> hand is low", "success": False, "suggestion": "raise it"}}
    (folder / "agents" / "judge_round0.json").write_text(json.dumps(judge))
    adjust = {"result": [{"frame": 1, "movement": {"left_wrist": "no_change", "right_wrist": "move_up"}}]}
    (folder / "agents" / "adjust_round1.json").write_text(json.dumps(adjust))
    (folder / "agents" / "judge_round1.json").write_text(
        json.dumps({"result": {"success": True, "suggestion": "No suggestion"}})
    )
    (folder / "report.json").write_text(json.dumps({"edit": {"mode": "harmon"}}))
    run = load_run(folder)
    assert run.human is not None and run.mode == "harmon" and run.text == "a person <b>waves</b>"
    assert [(e.label, e.lane) for e in run.timeline] == [("nod", "head"), ("wave (right)", "body")]
    assert [r.success for r in run.rounds] == [False, True]
    assert run.rounds[0].commands == ((1, "no_change", "move_up"),)
    html = rounds_html(run) + description_html(run) + timeline_html(run.timeline, run.motion.duration, 0.3)
    assert "<b>waves</b>" not in html and "&lt;b&gt;waves&lt;/b&gt;" in html and "&lt;i&gt;right" in html
    assert "move_up" in rounds_html(run) and "does not match" in rounds_html(run)
    assert timeline_html((), 1.0, 0.0).startswith("<div") and "no plan.json" in timeline_html((), 1.0, 0.0)


def test_broken_side_files_are_skipped_not_fatal(robot, tmp_path):
    folder = _folder(robot, tmp_path / "run")
    (folder / "plan.json").write_text("{broken")
    (folder / "report.json").write_text("[]")
    (folder / "human_motion.npy").write_bytes(b"not numpy")
    run = load_run(folder)
    assert run.timeline == () and run.rounds == () and run.human is None and run.mode == ""
    assert timeline_from_plan({"plan": {"actions": [{"kind": "x", "start": "soon"}, 3]}}) == ()


def test_folders_without_a_motion_are_refused_and_names_stay_unique(robot, tmp_path):
    with pytest.raises(InputError, match="has no motion.npz"):
        load_run(tmp_path)
    with pytest.raises(InputError, match="no such folder"):
        load_run(tmp_path / "missing")
    a = _folder(robot, tmp_path / "a" / "run")
    b = _folder(robot, tmp_path / "b" / "run")
    assert [r.name for r in load_runs([a, b])] == ["run", "run (2)"]


def test_the_command_refuses_a_folder_without_a_motion_in_one_line(tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "harmon", "view", str(tmp_path)], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 2 and "motion.npz" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr
