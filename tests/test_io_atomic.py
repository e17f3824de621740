"""Output folders appear whole or not at all; a killed run's temporary folder goes with the next run."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from harmon.errors import InputError
from harmon.io.atomic import atomic_output_dir
from harmon.io.outdir import OWNER_FILE


def _earlier_output(folder):
    folder.mkdir()
    (folder / "config.json").write_text(json.dumps({"harmon": {"version": "0.1.0", "command": "generate"}}))
    (folder / "old.txt").write_text("old")
    return folder


def test_success_replaces_an_earlier_output_whole(tmp_path):
    out = _earlier_output(tmp_path / "out")
    with atomic_output_dir(out) as tmp:
        (tmp / "new.txt").write_text("new")
        assert (out / "old.txt").exists()  # untouched until the end
    assert sorted(p.name for p in out.iterdir()) == ["new.txt"]  # no owner record left behind
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_failure_or_ctrl_c_leaves_the_old_folder_no_temporary_and_no_new_parents(tmp_path):
    out = _earlier_output(tmp_path / "out")
    for exc in (RuntimeError("stage failed"), KeyboardInterrupt()):
        with pytest.raises(type(exc)):
            with atomic_output_dir(out) as tmp:
                (tmp / "half.txt").write_text("half")
                raise exc
        assert sorted(p.name for p in out.iterdir()) == ["config.json", "old.txt"]
        assert [p.name for p in tmp_path.iterdir()] == ["out"]
    with pytest.raises(RuntimeError):
        with atomic_output_dir(tmp_path / "a" / "b" / "out"):
            raise RuntimeError("stage failed")
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # a/b made for the run are gone again


def test_unsafe_folders_are_refused_before_anything_is_written(tmp_path):
    notes = tmp_path / "notes.txt"
    notes.write_text("mine")
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.tex").write_text("mine")
    for out, message in ((notes, "is a file"), (mine, "not a Harmon output")):
        with pytest.raises(InputError, match=message):
            with atomic_output_dir(out):
                pytest.fail("a refused folder must not be written")
    assert notes.read_text() == "mine" and [p.name for p in mine.iterdir()] == ["thesis.tex"]
    with atomic_output_dir(mine, force=True) as tmp:
        (tmp / "motion.npz").write_text("x")
    assert [p.name for p in mine.iterdir()] == ["motion.npz"]


def test_a_killed_runs_temporary_folder_is_removed_by_the_next_run(tmp_path):
    out = tmp_path / "out"
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    stale = tmp_path / ".out.k1ll3d.tmp"
    stale.mkdir()
    (stale / OWNER_FILE).write_text(f"{dead.stdout.strip()} 1\n")
    (stale / "motion.npz").write_text("half")
    alive = tmp_path / ".out.alive.tmp"
    alive.mkdir()
    (alive / OWNER_FILE).write_text(f"{os.getpid()} ?\n")  # another run into the same folder, still going
    with atomic_output_dir(out) as tmp:
        (tmp / "a").write_text("a")
    assert not stale.exists() and alive.is_dir() and (out / "a").is_file()


def test_an_output_moved_aside_by_a_killed_run_is_restored(tmp_path):
    aside = tmp_path / ".out.old-.out.x.tmp"
    aside.mkdir()
    (aside / "report.json").write_text("{}")
    with pytest.raises(RuntimeError):
        with atomic_output_dir(tmp_path / "out"):
            raise RuntimeError("stage failed")
    assert (tmp_path / "out" / "report.json").is_file() and not aside.exists()


def test_new_folder_gets_the_usual_permissions(tmp_path):
    umask = os.umask(0o022)
    try:
        with atomic_output_dir(tmp_path / "out") as tmp:
            (tmp / "a").write_text("a")
    finally:
        os.umask(umask)
    assert (tmp_path / "out").stat().st_mode & 0o777 == 0o755
