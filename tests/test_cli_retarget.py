"""``harmon retarget`` from the command line: outputs, and bad input ending cleanly."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from harmon.cli import main
from harmon.io.motion_file import load_robot_motion


def _run(args, capsys):
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_retarget_humanml3d_writes_the_output_contract(shared_data, tmp_path, capsys):
    out = tmp_path / "out"
    code, _, err = _run(["retarget", str(shared_data / "humanml3d" / "012314_joints.npy"), "--out", str(out)], capsys)
    assert code == 0, err
    motion = load_robot_motion(out)
    assert motion.robot == "gr1t1" and motion.fps == 20.0 and motion.num_frames == 170
    assert len(motion.joint_names) == 54 and "L_index_intermediate_joint" in motion.joint_names
    report = json.loads((out / "report.json").read_text())
    assert report["frames"] == 170
    assert set(report["stages_s"]) >= {"import", "retarget"}
    assert report["retarget"]["keypoint_error"]["groups"]["left_arm"]["mean_cm"] < 5


@pytest.mark.parametrize(
    "name, content, needle",
    [
        ("nan.npy", "nan", "NaN"),
        ("shape.npy", "shape", "shape"),
        ("missing.npy", None, "no such"),
        ("cut.bvh", "truncated", "bvh"),
    ],
)
def test_bad_input_is_one_line_exit_2_and_no_output(name, content, needle, tmp_path, capsys):
    path = tmp_path / name
    if content == "nan":
        arr = np.zeros((10, 22, 3))
        arr[3, 4, 1] = np.nan
        np.save(path, arr)
    elif content == "shape":
        np.save(path, np.zeros((10, 21, 3)))
    elif content == "truncated":
        path.write_text(
            "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        )
    out = tmp_path / "out"
    code, _stdout, err = _run(["retarget", str(path), "--out", str(out)], capsys)
    assert code == 2
    lines = [line for line in err.strip().splitlines() if line]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert needle.lower() in err.lower()
    assert not out.exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".out")]


def test_unknown_robot_is_refused_with_the_valid_names(shared_data, tmp_path, capsys):
    code, _, err = _run(
        [
            "retarget",
            str(shared_data / "humanml3d" / "012314_joints.npy"),
            "--out",
            str(tmp_path / "o"),
            "--robot",
            "gr9",
        ],
        capsys,
    )
    assert code == 2 and "gr1t1" in err and "gr9" in err


def test_console_script_reports_usage_errors_with_exit_2(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "harmon", "retarget"], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr


def _three_clips(shared_data, folder):
    import shutil

    folder.mkdir()
    for label in ("dash", "run", "walk-back"):
        src = sorted((shared_data / "bandai").glob(f"dataset-*_{label}_normal_*.bvh"))[0]
        shutil.copy(src, folder / src.name)
    return folder


def test_a_folder_is_a_batch_with_an_index_and_the_single_file_contract_stays(shared_data, tmp_path, capsys):
    inputs = _three_clips(shared_data, tmp_path / "in")
    (inputs / "bad.npy").write_bytes(b"not numpy")
    out = tmp_path / "out"
    code, stdout, err = _run(["retarget", str(inputs), "--out", str(out), "--jobs", "1"], capsys)
    assert code == 1  # one input failed
    assert "4 inputs, 3 done" in " ".join(stdout.split())
    assert len([line for line in err.splitlines() if line.startswith("harmon: failed:")]) == 1 and "bad.npy" in err
    index = [json.loads(line) for line in (out / "index.jsonl").read_text().splitlines()]
    assert sorted(r["status"] for r in index) == ["done", "done", "done", "failed"]
    for r in index:
        if r["status"] == "done":
            assert load_robot_motion(out / r["output"]).num_frames == r["frames"]
    # the glob form, resumed: nothing to do
    code, stdout, _ = _run(["retarget", str(inputs / "*.bvh"), "--out", str(out)], capsys)
    assert code == 0 and "3 done (3 unchanged, skipped)" in " ".join(stdout.split())


@pytest.mark.slow
def test_a_batch_killed_half_way_resumes_without_redoing_finished_inputs(shared_data, tmp_path):
    import os
    import signal
    import time

    inputs = tmp_path / "in"
    inputs.mkdir()
    import shutil

    for src in sorted((shared_data / "bandai").glob("*.bvh"))[:8]:
        shutil.copy(src, inputs / src.name)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "harmon", "retarget", str(inputs), "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    index = out / "index.jsonl"
    deadline = time.time() + 240
    while time.time() < deadline and (not index.is_file() or len(index.read_text().splitlines()) < 3):
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    finished = {json.loads(line)["input"] for line in index.read_text().splitlines()}
    assert 3 <= len(finished) < 8, "the batch was not killed half way"
    second = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert second.returncode == 0, second.stderr
    assert f"({len(finished)} unchanged, skipped)" in " ".join(second.stdout.split())
    records = [json.loads(line) for line in index.read_text().splitlines()]
    assert len(records) == 8 and all(r["status"] == "done" for r in records)
