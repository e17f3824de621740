"""``harmon export`` on the command line: one motion, a batch (local processes, Ray), the simulated
motion, and every refusal as one line with exit code 2 and nothing written."""

from __future__ import annotations

import json

import numpy as np
import pytest

from harmon.cli import main
from harmon.types import RobotMotion
from tests.export_cases import batch_output, motion_folder, turning_wave


def _run(args, capsys):
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def _listing(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


@pytest.fixture(scope="module")
def wave(tmp_path_factory):
    return motion_folder(tmp_path_factory.mktemp("cli") / "wave", turning_wave(fps=30.0, seconds=1.0))


def test_one_motion_folder_becomes_one_file_a_manifest_and_a_config(wave, tmp_path, capsys):
    code, out, err = _run(["export", str(wave), "--format", "mjlab", "--out", str(tmp_path / "o")], capsys)
    assert code == 0 and err == ""
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["config.json", "manifest.json", "wave.npz"]
    manifest = json.loads((tmp_path / "o" / "manifest.json").read_text())
    assert manifest["trainer_format"] == "mjlab" and manifest["fps"] == 50.0 and manifest["robot"] == "gr1t1"
    assert manifest["clips"][0]["frames"] == 51 and manifest["clips"][0]["source"].endswith("motion.npz")
    config = json.loads((tmp_path / "o" / "config.json").read_text())
    assert config["harmon"]["command"] == "export" and config["format"] == "mjlab" and config["fps"] is None
    assert config["source"] == "motion" and config["robot"] == "gr1t1" and config["input"] == str(wave.resolve())
    assert "1 clip(s), 51 frames at 50 fps" in " ".join(out.split())
    code, _, _ = _run(["export", str(wave / "motion.npz"), "--format", "gmr", "--out", str(tmp_path / "o")], capsys)
    assert code == 0 and (tmp_path / "o" / "wave.pkl").is_file()  # an earlier export is replaced whole
    assert not (tmp_path / "o" / "wave.npz").exists()


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        ([], "Missing option '--format'"),
        (["--format", "florbs"], "Invalid value for '--format'"),
        (["--format", "sonic"], "--format sonic cannot describe robot 'gr1t1': SONIC's deployment drives"),
        (["--format", "mjlab", "--fps", "0"], "--fps: must be between 1 and 1000 Hz"),
        (["--format", "sonic", "--fps", "30"], "cannot describe robot"),
        (["--format", "mjlab", "--source", "sim"], "no simulated motion; run harmon execute"),
        (["--format", "mjlab", "--jobs", "2"], "--jobs: applies only to a batch output"),
        (["--format", "mjlab", "--robot", "gr9"], "gr9"),
    ],
)
def test_refusals_are_one_line_exit_2_and_nothing_written(wave, tmp_path, capsys, extra, needle):
    before = _listing(tmp_path)
    code, _, err = _run(["export", str(wave), "--out", str(tmp_path / "o"), *extra], capsys)
    lines = [line for line in err.splitlines() if line.strip()]
    assert code == 2 and len(lines) == 1 and lines[0].startswith("harmon: error: ") and needle in err, err
    assert _listing(tmp_path) == before


def test_a_missing_motion_and_a_foreign_folder_are_refused(wave, tmp_path, capsys):
    code, _, err = _run(["export", str(tmp_path / "nothing"), "--format", "csv", "--out", str(tmp_path / "o")], capsys)
    assert code == 2 and "no such motion folder, motion file or batch output" in err
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "thesis.tex").write_text("keep me")
    code, _, err = _run(["export", str(wave), "--format", "csv", "--out", str(tmp_path / "mine")], capsys)
    assert code == 2 and "not a Harmon output" in err and (tmp_path / "mine" / "thesis.tex").read_text() == "keep me"


def test_a_batch_exports_every_finished_motion_on_local_processes(tmp_path, capsys):
    motions = {"a": turning_wave(fps=30.0, seconds=1.0), "sub/b": turning_wave(fps=50.0, seconds=0.5)}
    batch = batch_output(tmp_path / "batch", motions, failed=("c",))
    args = ["export", str(batch), "--format", "holosoma", "--out", str(tmp_path / "o"), "--jobs", "2"]
    code, out, err = _run(args, capsys)
    assert code == 0, err
    assert "2 clip(s), 77 frames" in " ".join(out.split())
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["a.npz", "config.json", "manifest.json", "sub__b.npz"]
    assert "harmon: note: skipped /data/c.bvh: its retargeting failed" in err
    frames = [len(np.load(tmp_path / "o" / f)["joint_pos"]) for f in ("a.npz", "sub__b.npz")]
    assert frames == [51, 26]
    same = ["export", str(batch / "index.jsonl"), "--format", "holosoma", "--out", str(tmp_path / "serial")]
    assert _run(same, capsys)[0] == 0
    for name in ("a.npz", "sub__b.npz"):
        assert np.array_equal(
            np.load(tmp_path / "o" / name)["body_pos_w"], np.load(tmp_path / "serial" / name)["body_pos_w"]
        )


def test_ray_without_a_cluster_is_one_line_and_writes_nothing(tmp_path, monkeypatch, capsys):
    pytest.importorskip("ray")
    monkeypatch.delenv("RAY_ADDRESS", raising=False)
    batch = batch_output(tmp_path / "batch", {"a": turning_wave(seconds=0.5)})
    before = _listing(tmp_path)
    code, _, err = _run(
        ["export", str(batch), "--format", "csv", "--out", str(tmp_path / "o"), "--ray", "auto"], capsys
    )
    lines = [line for line in err.splitlines() if line.strip()]
    assert code == 2 and len(lines) == 1 and lines[0].startswith("harmon: error: --ray auto: no Ray cluster there")
    assert _listing(tmp_path) == before


def test_a_clip_whose_joints_are_not_the_robots_fails_alone_and_says_why(tmp_path, capsys):
    wave = turning_wave(fps=30.0, seconds=0.5)
    short = RobotMotion(
        wave.robot, wave.fps, wave.joint_names[1:], wave.joint_pos[:, 1:], wave.root_pos, wave.root_quat
    )
    batch = batch_output(tmp_path / "batch", {"a": wave, "b": short})
    code, out, err = _run(["export", str(batch), "--format", "csv", "--out", str(tmp_path / "o")], capsys)
    assert code == 1 and "1 clip(s)" in out and (tmp_path / "o" / "a.csv").is_file()
    assert "harmon: failed: " in err and "its joints do not match robot 'gr1t1'" in err
    assert f"missing ['{wave.joint_names[0]}']" in err
    manifest = json.loads((tmp_path / "o" / "manifest.json").read_text())
    assert [f["name"] for f in manifest["failed"]] == ["b"]


@pytest.mark.slow
def test_ray_tasks_give_the_files_of_a_serial_export(tmp_path, capsys):
    ray = pytest.importorskip("ray")
    batch = batch_output(tmp_path / "batch", {"a": turning_wave(seconds=0.5), "b": turning_wave(seconds=0.6)})
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        args = ["export", str(batch), "--format", "mjlab", "--out", str(tmp_path / "ray"), "--ray", "local"]
        assert _run(args, capsys)[0] == 0
    finally:
        ray.shutdown()
    assert _run(["export", str(batch), "--format", "mjlab", "--out", str(tmp_path / "serial")], capsys)[0] == 0
    for name in ("a.npz", "b.npz", "packed/body_pos_w.npy"):
        a, b = tmp_path / "ray" / name, tmp_path / "serial" / name
        assert a.read_bytes() == b.read_bytes(), name


@pytest.mark.slow
def test_the_simulated_motion_exports_after_harmon_execute_sim(wave, tmp_path, capsys):
    run = tmp_path / "run"
    run.mkdir()
    (run / "motion.npz").write_bytes((wave / "motion.npz").read_bytes())
    assert _run(["execute", str(run), "--out", str(run), "--sim", "--no-video"], capsys)[0] == 0
    assert (run / "execute" / "sim" / "motion.npz").is_file()
    code, _, err = _run(
        ["export", str(run), "--format", "mjlab", "--source", "sim", "--out", str(tmp_path / "o")], capsys
    )
    assert code == 0, err
    manifest = json.loads((tmp_path / "o" / "manifest.json").read_text())
    assert manifest["source"] == "sim" and manifest["clips"][0]["source"].endswith("execute/sim/motion.npz")
    assert manifest["clips"][0]["name"] == "run"
