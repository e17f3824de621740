"""Prompt files: the shared dev set loads; each kind of bad line is reported with its line number."""

from __future__ import annotations

import json

import pytest

from harmon.errors import InputError
from harmon.evaluate.prompts import load_prompts
from harmon.robots import get_spec

KEYPOINTS = tuple(get_spec("gr1t1").keypoints)
GOOD = {"id": "p1", "text": "a person bows", "preds": [{"type": "max", "signal": "torso.pitch", "min": 20}]}


def test_the_dev_prompts_load(shared_eval):
    prompts = load_prompts(shared_eval / "dev_prompts.jsonl", KEYPOINTS)
    assert len(prompts) == 30 and prompts[0].id == "d01" and prompts[0].line == 1
    assert prompts[13].text == "a person bows" and len(prompts[13].preds) == 1


def test_blank_lines_are_skipped_and_lines_counted(tmp_path):
    path = tmp_path / "p.jsonl"
    path.write_text("\n" + json.dumps(GOOD) + "\n\n" + json.dumps({**GOOD, "id": "p2"}) + "\n")
    prompts = load_prompts(path, KEYPOINTS)
    assert [(p.id, p.line) for p in prompts] == [("p1", 2), ("p2", 4)]


@pytest.mark.parametrize(
    "second_line, needle",
    [
        ('{"id": "p2", "text": "x", "preds": [}', "not valid JSON"),
        ('["p2", "text"]', "JSON object"),
        (json.dumps({"text": "a person jumps", "preds": []}), "'id'"),
        (json.dumps({"id": "../escape", "text": "a person jumps", "preds": []}), "'id'"),
        (json.dumps({"id": "p1", "text": "a person jumps", "preds": []}), "duplicate id 'p1' (first on line 1)"),
        (json.dumps({"id": "p2", "preds": []}), "prompt p2: missing or empty 'text'"),
        (json.dumps({"id": "p2", "text": "a person jumps"}), "prompt p2: missing 'preds'"),
        (
            json.dumps({"id": "p2", "text": "jump", "preds": [{"type": "max", "signal": "root.h", "min": 1}]}),
            "prompt p2: preds[0].signal",
        ),
    ],
)
def test_bad_lines_name_the_file_and_line(tmp_path, second_line, needle):
    path = tmp_path / "p.jsonl"
    path.write_text(json.dumps(GOOD) + "\n" + second_line + "\n")
    with pytest.raises(InputError) as info:
        load_prompts(path, KEYPOINTS)
    message = str(info.value)
    assert message.startswith(f"{path}:2: ") and needle in message, message


def test_missing_or_empty_files(tmp_path):
    with pytest.raises(InputError, match="no such prompts file"):
        load_prompts(tmp_path / "none.jsonl", KEYPOINTS)
    (tmp_path / "empty.jsonl").write_text("\n\n")
    with pytest.raises(InputError, match="no prompts"):
        load_prompts(tmp_path / "empty.jsonl", KEYPOINTS)


def test_a_study_reads_only_ids_and_texts(tmp_path):
    path = tmp_path / "p.jsonl"
    bad_pred = {"id": "p3", "text": "a person jumps", "preds": [{"type": "nonsense"}]}
    lines = [GOOD, {"id": "p2", "text": "a person nods"}, bad_pred]
    path.write_text("".join(json.dumps(line) + "\n" for line in lines))
    prompts = load_prompts(path, KEYPOINTS, with_preds=False)
    assert [(p.id, p.text, p.preds) for p in prompts] == [
        ("p1", "a person bows", ()),
        ("p2", "a person nods", ()),
        ("p3", "a person jumps", ()),
    ]
    with pytest.raises(InputError, match="duplicate id"):
        path.write_text(json.dumps(GOOD) + "\n" + json.dumps(GOOD) + "\n")
        load_prompts(path, KEYPOINTS, with_preds=False)
