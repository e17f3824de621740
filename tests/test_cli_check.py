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


def test_skipped_checks_are_counted_apart_from_passed_ones(tmp_path, capsys):
    result, _ = standing()
    save_robot_motion(result.motion, tmp_path / "motion.npz")
    assert main(["check", str(tmp_path), "--no-collisions"]) == 0
    out = " ".join(capsys.readouterr().out.split())
    skipped = out.count("skipped │") + out.count("skipped ┃")  # rows of the table
    tally = out.split(" checks pass")[0].split()[-3:]  # "N / M"
    passed, total = int(tally[0]), int(tally[2])
    assert passed == total and f"{skipped} skipped" in out and skipped >= 2  # collisions, and tracking: no human


def test_a_value_just_over_its_limit_is_shown_with_the_digits_that_say_so():
    from harmon.commands.measured import against, beside

    assert beside(4.0004, 4.0) == "4.0004" and beside(3.9996, 4.0) == "3.9996" and beside(4.0, 4.0) == "4"
    assert beside(0.186, 0.05) == "0.186" and beside(1234567.0, 4.0) == "1.23e+06"
    assert against(4.0004, "<=", 4, "cm") == "4.0004 cm (limit <= 4 cm)"
    assert against(None, ">=", 0.9) == "n/a (limit >= 0.9)"
