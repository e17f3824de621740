"""Which folders a run may write: the current folder, its parents, the input's folder, others' files."""

from __future__ import annotations

import json

import pytest

from harmon.errors import InputError
from harmon.io.config import write_config
from harmon.io.outdir import check_out_dir, is_harmon_output


def test_current_folder_and_its_parents_are_never_replaced(tmp_path, monkeypatch):
    (tmp_path / "run").mkdir()
    monkeypatch.chdir(tmp_path / "run")
    for out, which in ((".", "the current folder"), ("..", "a parent of the current folder"), ("/", "a parent")):
        with pytest.raises(InputError, match=which):
            check_out_dir(out, force=True)
    assert check_out_dir(".", in_place=True) == tmp_path / "run"  # writing some files into it is fine


def test_a_folder_holding_the_input_is_refused_even_with_force(tmp_path):
    (tmp_path / "data").mkdir()
    clip = tmp_path / "data" / "clip.bvh"
    clip.write_text("HIERARCHY")
    with pytest.raises(InputError, match="holds the input"):
        check_out_dir(tmp_path / "data", force=True, inputs=[clip])
    with pytest.raises(InputError, match="holds the input"):
        check_out_dir(tmp_path, force=True, inputs=[clip])


def test_earlier_outputs_are_recognised_by_their_config_or_report(tmp_path):
    new, old, other, broken = (tmp_path / n for n in ("new", "old", "other", "broken"))
    for folder in (new, old, other, broken):
        folder.mkdir()
    write_config(new, "generate", {"seed": 0})
    (old / "report.json").write_text("{}")  # written before config.json existed
    (other / "config.json").write_text(json.dumps({"model": "resnet"}))
    (broken / "config.json").write_text("{")
    assert is_harmon_output(new) and is_harmon_output(old)
    assert not is_harmon_output(other) and not is_harmon_output(broken)
    assert check_out_dir(new) == new
    with pytest.raises(InputError, match=r"1 item\(s\) that is not a Harmon output \(e.g. 'config.json'\)"):
        check_out_dir(other)
    assert check_out_dir(other, force=True) == other
    assert json.loads((new / "config.json").read_text())["harmon"]["command"] == "generate"


def test_empty_and_missing_folders_are_fine_a_plain_file_needs_force(tmp_path):
    (tmp_path / "empty").mkdir()
    (tmp_path / "file").write_text("x")
    assert check_out_dir(tmp_path / "empty") == tmp_path / "empty"
    assert check_out_dir(tmp_path / "a" / "b") == tmp_path / "a" / "b"
    with pytest.raises(InputError, match="is a file, not a folder; choose another --out or pass --force"):
        check_out_dir(tmp_path / "file")
    assert check_out_dir(tmp_path / "file", force=True) == tmp_path / "file"
    with pytest.raises(InputError, match="is a file"):
        check_out_dir(tmp_path / "file", force=True, in_place=True)
