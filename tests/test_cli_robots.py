"""``harmon robots`` lists every built-in robot with its DoF per group; ``harmon robot check`` on one."""

from __future__ import annotations

from harmon.cli import main
from harmon.robots import available, load_robot


def test_robots_lists_every_built_in_robot_with_its_groups_and_hands(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "160")
    assert main(["robots"]) == 0
    out = capsys.readouterr().out
    rows = {line.split("│")[1].strip(): line for line in out.splitlines() if line.count("│") > 6}
    assert set(rows) - {"name"} == set(available())
    for name in available():
        groups = load_robot(name).spec.groups
        cells = [c.strip() for c in rows[name].split("│")[1:-1]]
        assert cells[2:5] == [str(len(groups[g])) for g in ("legs", "waist", "head")]
    assert "12 DoF, 5 fingers" in rows["gr3"] and "6 DoF, 5 fingers" in rows["gr1t1"]
    assert "harmon robot init" in out


def test_robot_check_on_a_built_in_gr1_lists_its_head_angles_and_the_grx_backend(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "200")
    assert main(["robot", "check", "gr1t1"]) == 0
    out = capsys.readouterr().out
    assert "yaw (head_yaw_joint), pitch (head_pitch_joint), roll (head_roll_joint)" in out
    assert "grx" in out and "spec OK" in out


def test_robot_check_of_a_missing_file_is_one_line_and_exit_2(tmp_path, capsys):
    assert main(["robot", "check", str(tmp_path / "nothing.toml")]) == 2
    err = capsys.readouterr().err.strip()
    assert "no such robot spec file" in err and len(err.splitlines()) == 1
