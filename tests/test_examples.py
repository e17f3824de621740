"""The example prompts shipped with Harmon (``examples/``) work on a fresh clone, without ../shared."""

from __future__ import annotations

import json
from pathlib import Path

from harmon.cli import main

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def test_the_example_prompts_pass_harmon_eval(tmp_path, capsys):
    out = tmp_path / "eval"
    assert main(["eval", str(EXAMPLES / "prompts.jsonl"), "--out", str(out)]) == 0, capsys.readouterr().err
    results = json.loads((out / "results.json").read_text())
    assert results["summary"]["total"] == 6 and results["summary"]["passed"] == 6, results["summary"]
