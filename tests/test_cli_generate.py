"""``harmon generate`` from the command line: the output folder, determinism, a real model endpoint."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from harmon.cli import main
from harmon.io.motion_file import load_robot_motion
from tests.chat_server import ChatServer
from tests.test_edit_loop import KEY, script_for


def _run(args, capsys):
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.err


def test_generate_writes_the_output_folder_and_same_seed_gives_same_motion(tmp_path, capsys):
    text = "a person walks forward and then waves with the left hand"
    outs = [tmp_path / name for name in ("a", "b")]
    for out in outs:
        code, err = _run(["generate", text, "--out", str(out), "--no-render", "--seed", "3"], capsys)
        assert code == 0, err
    names = {p.name for p in outs[0].iterdir()}
    assert {"motion.npz", "human_motion.npy", "plan.json", "report.json", "agents"} <= names
    a, b = (load_robot_motion(o) for o in outs)
    assert a.text == text and a.robot == "gr1t1"
    assert np.array_equal(a.joint_pos, b.joint_pos) and np.array_equal(a.root_pos, b.root_pos)
    assert a.root_pos[-1, 0] > 0.8  # walked forward
    human = np.load(outs[0] / "human_motion.npy")
    assert human.shape == (a.num_frames, 22, 3)
    plan = json.loads((outs[0] / "plan.json").read_text())
    assert [x["kind"] for x in plan["plan"]["actions"]][:2] == ["walk", "wave"] and plan["unparsed"] == []
    report = json.loads((outs[0] / "report.json").read_text())
    assert {"generate", "retarget", "edit", "quality"} <= set(report["stages_s"])


def test_the_quality_reported_is_that_of_the_edited_motion_the_user_gets(tmp_path, capsys):
    """Editing changes the head and fingers after retargeting: report.json and the terminal give the
    figures ``harmon check`` gives for the motion.npz written, not those of the motion before editing."""
    from harmon.quality import assess_saved
    from harmon.robots.saved import open_motion

    out = tmp_path / "edited"
    text = "a person nods and makes a fist with the left hand"
    code, _ = _run(["generate", text, "--out", str(out), "--no-render"], capsys)
    assert code == 0
    report = json.loads((out / "report.json").read_text())
    assert "quality" not in report["retarget"]
    saved = open_motion(out)  # what `harmon check DIR` reads
    checked, _ = assess_saved(saved)
    motion = saved.motion
    reported = {c["metric"]: c for c in report["quality"]["checks"]}
    assert set(reported) == {c.threshold.metric for c in checked.checks}
    for check in checked.checks:
        got = reported[check.threshold.metric]
        assert got["passed"] == check.passed
        assert got["value"] == pytest.approx(check.value, rel=1e-3, abs=1e-6)  # collision depths: solver ulps
    assert report["edit"]["head"] is not None  # the head was edited after retargeting
    assert np.ptp(motion.column("head_pitch_joint")) > np.radians(5)


@pytest.mark.slow
def test_same_seed_gives_the_same_bytes_in_fresh_processes(tmp_path):
    """Two processes with different string hashing (what differed between runs): identical files."""
    text = "a person waves with the right hand and nods"
    for name, hashing in (("a", "1"), ("b", "2")):
        env = {**os.environ, "PYTHONHASHSEED": hashing}
        args = [sys.executable, "-m", "harmon", "generate", text, "--out", str(tmp_path / name), "--no-render"]
        done = subprocess.run([*args, "--seed", "5"], env=env, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
    for name in ("motion.npz", "human_motion.npy", "plan.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name


def test_generate_with_a_model_endpoint_edits_head_and_fingers_and_hides_the_key(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("HARMON_LLM_API_KEY", KEY)
    out = tmp_path / "vlm"
    text = "a person raises the right hand to the side, gives a thumbs up and looks to the left"
    with ChatServer(script_for([True], {})) as server:
        code, err = _run(
            [
                "generate",
                text,
                "--out",
                str(out),
                "--no-render",
                "--llm",
                "test-vlm",
                "--llm-base-url",
                server.base_url,
            ],
            capsys,
        )
        roles = server.roles()
    assert code == 0, err
    assert {"plan", "split", "head", "fingers", "classify", "judge"} <= set(roles)
    planned = json.loads((out / "plan.json").read_text())["plan"]
    assert planned["extra"]["planned_by"].startswith("test-vlm")  # the model read the body too
    assert [a["kind"] for a in planned["actions"]] == ["raise"] and (out / "agents" / "plan.json").is_file()
    motion = load_robot_motion(out)
    assert np.degrees(motion.column("head_yaw_joint")[10]) == pytest.approx(60.0, abs=2.0)  # looks left
    assert len(list((out / "agents").glob("*.json"))) >= 5
    for path in out.rglob("*"):
        if path.is_file() and path.suffix in (".json", ".jsonl", ".txt"):
            assert KEY not in path.read_text(), path


@pytest.mark.parametrize(
    "extra, needle",
    [
        (["--generator", "library"], "--library"),
        (["--mode", "dreaming"], "'dreaming' is not one of 'harmon', 'retarget-only'"),
        (["--duration", "0.1"], "--duration"),
        (["--robot", "gr9"], "gr1t1"),
    ],
)
def test_bad_options_end_with_one_line_and_no_folder(extra, needle, tmp_path, capsys):
    out = tmp_path / "out"
    code, err = _run(["generate", "a person waves", "--out", str(out), "--no-render", *extra], capsys)
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_every_phrase_is_done_or_named_on_stderr_and_in_the_plan(tmp_path, capsys):
    out = tmp_path / "o"
    text = "a person walks forward two meters, then jumps in a figure eight and juggles fire"
    code, err = _run(["generate", text, "--out", str(out), "--no-render"], capsys)
    assert code == 0
    assert 'not done: figure eight path ("jumps figure eight")' in err
    assert "not understood (left out of the motion): 'fire'" in err
    plan = json.loads((out / "plan.json").read_text())["plan"]
    reading = {r["words"]: r for r in plan["reading"]}
    assert [plan["actions"][int(i.split("/")[1])]["kind"] for i in reading["walks forward 2 meters"]["items"]] == [
        "walk"
    ]
    assert reading["juggles"]["items"] and reading["fire"]["note"] == "not understood"
