"""``harmon render``: files into the motion's folder or a new one; bad input is one line and exit 2."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.cli import main
from harmon.io.motion_file import save_robot_motion


@pytest.fixture()
def run_dir(robot, tmp_path):
    frames = 8
    q = np.zeros((frames, len(robot.joint_names)))
    q[:, robot.index("left_shoulder_roll_joint")] = 0.4
    motion = robot.make_motion(20.0, q, np.tile([0.0, 0.0, 0.923], (frames, 1)), np.tile([1.0, 0, 0, 0], (frames, 1)))
    folder = tmp_path / "run"
    folder.mkdir()
    save_robot_motion(motion, folder / "motion.npz")
    return folder


def test_render_into_the_motion_folder(run_dir, capsys):
    before = (run_dir / "motion.npz").read_bytes()
    assert main(["render", str(run_dir), "--out", str(run_dir), "--frames", "3", "--size", "64", "--fps", "10"]) == 0
    assert (run_dir / "motion.npz").read_bytes() == before
    assert sorted(p.name for p in (run_dir / "frames").iterdir()) == ["frame_00.png", "frame_01.png", "frame_02.png"]
    assert (run_dir / "frames.png").is_file() and (run_dir / "video.mp4").is_file()
    assert "[0, 4, 7]" in capsys.readouterr().out


def test_with_human_draws_the_human_file_beside_the_motion(run_dir, tmp_path):
    np.save(run_dir / "human_motion.npy", np.tile(np.linspace(0, 1.5, 66).reshape(1, 22, 3), (8, 1, 1)))
    out = tmp_path / "human"
    assert (
        main(["render", str(run_dir / "motion.npz"), "--out", str(out), "--size", "64", "--with-human", "--no-video"])
        == 0
    )
    assert (out / "frames.png").is_file() and not (out / "video.mp4").exists()
    assert '"with_human": true' in (out / "render.json").read_text()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--frames", "0"], "--frames"),
        (["--size", "10"], "--size"),
        (["--view", "top"], "top"),
        (["--fps", "0"], "--fps"),
        (["--with-human"], "human_motion.npy"),
    ],
)
def test_bad_options_give_one_line_and_exit_2(run_dir, tmp_path, capsys, args, message):
    out = tmp_path / "out"
    assert main(["render", str(run_dir), "--out", str(out), *args]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1 and "Traceback" not in err
    assert not out.exists()


def test_missing_motion_gives_one_line_and_exit_2(tmp_path, capsys):
    assert main(["render", str(tmp_path / "nothing"), "--out", str(tmp_path / "out")]) == 2
    assert "no such motion file" in capsys.readouterr().err


def test_plan_times_choose_the_frames_and_the_camera_is_recorded(run_dir, tmp_path):
    import json

    plan = {"plan": {"actions": [{"kind": "raise", "side": "left", "start": 0.1, "end": 0.2}]}}
    (run_dir / "plan.json").write_text(json.dumps(plan))
    out = tmp_path / "turning"
    args = ["render", str(run_dir), "--out", str(out), "--frames", "2", "--size", "64", "--no-video"]
    assert main([*args, "--camera", "follow-heading"]) == 0
    info = json.loads((out / "render.json").read_text())
    assert info["camera"] == "follow-heading" and info["frame_source"] == "plan"
    assert "raise" in [f["reason"] for f in info["frames"]]
    assert main([*args, "--sampling", "equal"]) == 0
    assert json.loads((out / "render.json").read_text())["frame_source"] == "equal"


def test_a_broken_plan_is_one_line_and_exit_2(run_dir, tmp_path, capsys):
    (run_dir / "plan.json").write_text("{broken")
    assert main(["render", str(run_dir), "--out", str(tmp_path / "x"), "--size", "64", "--no-video"]) == 2
    err = capsys.readouterr().err
    assert "plan.json" in err and len(err.strip().splitlines()) == 1
    assert main(["render", str(run_dir), "--out", str(tmp_path / "x"), "--camera", "spin"]) == 2
