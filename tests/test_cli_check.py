"""``harmon check``: a table of every metric, exit 0 when all pass, 1 when one fails, 2 on bad input."""

from __future__ import annotations

from harmon.cli import main
from harmon.io.motion_file import save_robot_motion
from tests.quality_motions import shifted, standing


def test_a_good_motion_passes_and_prints_every_metric(tmp_path, capsys):
    result, _ = standing()
    save_robot_motion(result.motion, tmp_path / "motion.npz")
    assert main(["check", str(tmp_path)]) == 0
    out = " ".join(capsys.readouterr().out.split())
    assert "feet.sliding_share" in out and "balance.com_inside_share" in out and "FAIL" not in out
    assert "tracking metrics skipped" in out  # no human_motion.npy beside it


def test_a_sliding_motion_fails_with_exit_1(tmp_path, capsys):
    result, _ = standing()
    save_robot_motion(shifted(result.motion, velocity=(0.8, 0.0, 0.0)), tmp_path / "motion.npz")
    assert main(["check", str(tmp_path / "motion.npz"), "--no-collisions"]) == 1
    out = capsys.readouterr().out
    assert "FAIL" in out and "checks pass" in out


def test_a_missing_motion_is_one_line_and_exit_2(tmp_path, capsys):
    assert main(["check", str(tmp_path / "nothing")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no such motion file" in err[0]
