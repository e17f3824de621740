"""``harmon eval``: bad prompt files end in one line and exit 2, leaving nothing behind."""

from __future__ import annotations

import json

import pytest

from harmon.cli import main

GOOD = {"id": "p1", "text": "a person bows", "preds": [{"type": "max", "signal": "torso.pitch", "min": 20}]}


def _run(args, capsys):
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.mark.parametrize(
    "content, needle",
    [
        (None, "no such prompts file"),
        (json.dumps(GOOD) + "\n{not json\n", "p.jsonl:2: not valid JSON"),
        (json.dumps({"text": "a person waves"}) + "\n", "p.jsonl:1: missing or invalid 'id'"),
        (json.dumps({"id": "w", "preds": []}) + "\n", "p.jsonl:1: prompt w: missing or empty 'text'"),
        (
            json.dumps({**GOOD, "preds": [{"type": "oscillates", "signal": "head.yaw", "min_reversals": 2}]}) + "\n",
            "prompt p1: preds[0]: missing key 'min_amplitude'",
        ),
    ],
)
def test_bad_prompt_files_are_one_line_exit_2_and_no_output(tmp_path, capsys, content, needle):
    path = tmp_path / "p.jsonl"
    if content is not None:
        path.write_text(content)
    out = tmp_path / "out"
    code, _, err = _run(["eval", str(path), "--out", str(out)], capsys)
    assert code == 2
    lines = [line for line in err.strip().splitlines() if line]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert needle in err, err
    assert not out.exists()


@pytest.mark.parametrize(
    "extra, needle",
    [
        (["--jobs", "0"], "--jobs"),
        (["--duration", "0.1"], "--duration"),
        (["--generator", "library"], "--library"),
        (["--robot", "nao"], "unknown robot 'nao'"),
        (["--mode", "vlm"], "'vlm' is not one of 'harmon', 'retarget-only'"),
    ],
)
def test_bad_options_are_one_line_exit_2(tmp_path, capsys, extra, needle):
    path = tmp_path / "p.jsonl"
    path.write_text(json.dumps(GOOD) + "\n")
    out = tmp_path / "out"
    code, _, err = _run(["eval", str(path), "--out", str(out), *extra], capsys)
    assert code == 2 and len(err.strip().splitlines()) == 1 and needle in err, err
    assert not out.exists()
