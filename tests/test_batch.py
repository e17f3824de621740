"""Retargeting a dataset: one folder per input, an index, resume, a bad file failing alone, processes and Ray
giving the same motions as a serial run."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from harmon.batch import BatchOptions, run_batch
from harmon.batch.index import Index
from harmon.batch.inputs import expand_inputs
from harmon.io.motion_file import load_robot_motion
from harmon.motion.importers.config import ImportConfig

SHORT = ("dash", "run", "walk-back")  # the three shortest Bandai clips (20-31 frames)


@pytest.fixture()
def clips(shared_data, tmp_path):
    folder = tmp_path / "in"
    (folder / "sub").mkdir(parents=True)
    for k, label in enumerate(SHORT):
        src = sorted((shared_data / "bandai").glob(f"dataset-*_{label}_normal_*.bvh"))[0]
        shutil.copy(src, (folder / "sub" if k == 2 else folder) / src.name)
    (folder / "broken.bvh").write_text("HIERARCHY\nROOT Hips\n{\n")
    (folder / "labels.json").write_text("{}")  # not a motion file: ignored
    return folder


def test_inputs_of_a_folder_and_of_a_glob(clips):
    root, files = expand_inputs(clips)
    assert root == clips and len(files) == 4 and all(f.suffix == ".bvh" for f in files)
    _, globbed = expand_inputs(str(clips / "*.bvh"))
    assert len(globbed) == 3  # not the one in sub/


def test_every_input_gets_a_folder_and_a_line_and_the_bad_one_fails_alone(clips, tmp_path):
    out = tmp_path / "out"
    seen = []
    result = run_batch(clips, out, progress=lambda done, total, record: seen.append((done, total, record.status)))
    assert [s[:2] for s in seen] == [(k, 4) for k in range(1, 5)]
    lines = [json.loads(line) for line in (out / "index.jsonl").read_text().splitlines()]
    assert len(lines) == 4
    failed = [r for r in lines if r["status"] == "failed"]
    assert len(failed) == 1 and failed[0]["input"].endswith("broken.bvh") and failed[0]["error"]
    done = [r for r in lines if r["status"] == "done"]
    assert {r["output"].split("/")[-1] for r in done} == {p.stem for p in clips.rglob("*_normal_*.bvh")}
    for r in done:
        assert (out / r["output"] / "motion.npz").is_file() and (out / r["output"] / "report.json").is_file()
        assert r["frames"] > 0 and r["seconds"] > 0 and "feet.sliding_share" in r["metrics"]
    assert any(r["output"].startswith("sub/") for r in done)
    assert not (out / "broken").exists()
    assert len(result.failed) == 1 and result.frames == sum(r["frames"] for r in done)


def test_a_second_run_skips_what_is_done_and_redoes_failed_and_changed_inputs(clips, tmp_path):
    out = tmp_path / "out"
    run_batch(clips, out)
    first = {r.input: r for r in Index(out).load().values()}
    changed = next(p for p in clips.glob("*_run_*.bvh"))
    changed.write_text(changed.read_text().replace("\n", "\n", 1) + "\n")  # same motion, other bytes
    ran = []
    again = run_batch(clips, out, progress=lambda d, t, r: ran.append(r.input))
    assert sorted(ran) == sorted([str(changed.resolve()), str((clips / "broken.bvh").resolve())])
    assert again.skipped == 2
    kept = {r.input: r for r in Index(out).load().values()}
    assert len(kept) == 4
    for key, record in kept.items():
        if key not in ran:
            assert record == first[key]
    assert len((out / "index.jsonl").read_text().splitlines()) == 4  # compacted
    options = run_batch(clips, out, BatchOptions(source=ImportConfig(fps=25.0)))  # other options: everything again
    assert options.skipped == 0


def test_the_summary_counts_quality_and_what_this_run_did(clips, tmp_path):
    from harmon.commands.batch import summary

    out = tmp_path / "out"
    first = run_batch(clips, out)
    line = summary(first)
    records = [r for r in first.records if r.status == "done"]
    passing = sum(bool(r.metrics and r.metrics["passed"]) for r in records)
    assert f"3 done (0 unchanged, skipped), 1 failed; {passing} of 3 pass every quality check" in line
    for record in records:  # the index names the checks each motion fails, as its report.json does
        report = json.loads((out / record.output / "report.json").read_text())
        failed = [c["metric"] for c in report["retarget"]["quality"]["checks"] if c["passed"] is False]
        assert record.failed_checks == failed
    failing = first.failing_checks()
    if failing:
        name, count = failing[0]
        assert f"failing most: {name} {count}" in line and count == max(c for _, c in failing)
    assert f"this run: 4 retargeted, {first.frames_run} frames in " in line and first.frames_run == first.frames
    (clips / "broken.bvh").unlink()
    again = run_batch(clips, out)
    line = summary(again)
    assert "3 done (3 unchanged, skipped), 0 failed" in line and "this run: nothing to retarget" in line
    assert " frames in " not in line  # a resume that did nothing claims no frames


def test_ray_without_a_cluster_is_one_line_and_writes_nothing(clips, tmp_path, monkeypatch, capsys):
    pytest.importorskip("ray")
    from harmon.cli import main

    monkeypatch.delenv("RAY_ADDRESS", raising=False)
    out = tmp_path / "out"
    assert main(["retarget", str(clips), "--out", str(out), "--ray", "auto"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert (
        len(err) == 1
        and err[0].startswith("harmon: error: --ray auto: no Ray cluster there")
        and "--address" not in err[0]
    )
    assert not out.exists()


@pytest.mark.slow
def test_local_processes_give_the_motions_of_a_serial_run(clips, tmp_path):
    serial = run_batch(clips, tmp_path / "serial")
    parallel = run_batch(clips, tmp_path / "parallel", jobs=2)
    assert [r.status for r in serial.records] == [r.status for r in parallel.records]
    for a, b in zip(serial.records, parallel.records, strict=True):
        if a.status == "done":
            ma = load_robot_motion(tmp_path / "serial" / a.output)
            mb = load_robot_motion(tmp_path / "parallel" / b.output)
            assert np.array_equal(ma.joint_pos, mb.joint_pos) and np.array_equal(ma.root_pos, mb.root_pos)


@pytest.mark.slow
def test_ray_tasks_give_the_motions_of_a_serial_run_on_every_bandai_clip(shared_data, tmp_path):
    ray = pytest.importorskip("ray")
    spec = str(shared_data / "bandai" / "*.bvh")
    serial = run_batch(spec, tmp_path / "serial")
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        distributed = run_batch(spec, tmp_path / "ray", ray_address="local")
    finally:
        ray.shutdown()
    assert len(serial.records) == 23 and all(r.status == "done" for r in distributed.records)
    for a, b in zip(serial.records, distributed.records, strict=True):
        ma = load_robot_motion(tmp_path / "serial" / a.output)
        mb = load_robot_motion(tmp_path / "ray" / b.output)
        assert np.array_equal(ma.joint_pos, mb.joint_pos) and np.array_equal(ma.root_quat, mb.root_quat), a.output
