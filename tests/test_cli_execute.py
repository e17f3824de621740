"""``harmon execute`` from the command line: the outputs, and bad input ending cleanly."""

from __future__ import annotations

import json

import numpy as np
import pytest

from harmon.cli import main
from harmon.execute import execute_motion
from harmon.execute.exporters import read_locomotion
from harmon.execute.locomotion import integrate_commands, path_error
from harmon.io.motion_file import save_robot_motion
from harmon.robots import load_robot
from tests.robot_motions import side_step


@pytest.fixture(scope="module")
def motion_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("motion")
    save_robot_motion(side_step(0.4, seconds=2.5), folder / "motion.npz")
    return folder


def test_execute_writes_every_export_and_the_report(motion_dir, tmp_path, capsys):
    out = tmp_path / "run"
    code = main(["execute", str(motion_dir), "--out", str(out), "--rate", "40"])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    folder = out / "execute"
    names = {
        "locomotion.json",
        "upper_body.npz",
        "upper_body.csv",
        "motion.pkl",
        "motion.csv",
        "report.json",
        "dry_run.jsonl",
    }
    assert names <= {p.name for p in folder.iterdir()}
    report = json.loads((folder / "report.json").read_text())
    assert report["rate_hz"] == 40.0 and report["safety"]["exported_violations"] == []
    assert report["backend"]["problems"] == 0 and report["locomotion"]["path_error_max_cm"] < 10
    assert "frames_in_collision" in report["self_collisions"] and report["balance"]["standing_segments"]
    rate, commands, _start, _ = read_locomotion(folder / "locomotion.json")
    assert rate == 40.0 and commands[:, 1].max() > 0.1  # it steps to the left
    assert "path error" in captured.out


def test_execute_motion_keeps_the_rest_of_the_folder(motion_dir, tmp_path):
    (tmp_path / "motion.npz").write_bytes((motion_dir / "motion.npz").read_bytes())
    from harmon.io.motion_file import load_robot_motion

    result = execute_motion(load_robot_motion(tmp_path), tmp_path, robot=load_robot("gr1t1"))
    assert (tmp_path / "motion.npz").is_file() and result.out_dir == tmp_path / "execute"
    pos, yaw = path_error(
        integrate_commands(result.plan.locomotion.commands, 50.0, result.plan.locomotion.start),
        result.plan.locomotion.target,
    )
    assert pos < 0.1 and yaw < 10 and result.files["report"].is_file()


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--rate", "0"], "rate"),
        (["--robot-backend", "ros"], "ros"),
        (["--robot-backend", "grx", "--grx-server", "127.0.0.1"], "walking"),  # refused before connecting
    ],
)
def test_bad_options_exit_2_without_output(motion_dir, tmp_path, capsys, args, needle):
    out = tmp_path / "run"
    code = main(["execute", str(motion_dir), "--out", str(out), *args])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1
    assert not (out / "execute").exists()


def test_missing_or_broken_motion_exits_2(tmp_path, capsys):
    assert main(["execute", str(tmp_path / "nothing"), "--out", str(tmp_path / "o")]) == 2
    assert "no such motion file" in capsys.readouterr().err
    bad = tmp_path / "bad"
    bad.mkdir()
    np.save(bad / "x.npy", np.zeros(3))
    (bad / "motion.npz").write_bytes(b"not a zip")
    assert main(["execute", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "is a text file, not a Harmon motion.npz" in capsys.readouterr().err
    assert not (tmp_path / "o" / "execute").exists()
