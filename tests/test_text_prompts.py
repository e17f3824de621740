"""The repository's own checkable prompts (``eval/text_prompts.jsonl``, the shared eval format): the
text read exactly (metres on the robot, the way back, path shapes, overlapping head cues, which hand,
counts), each judged on the robot motion by its predicates."""

from __future__ import annotations

from pathlib import Path

import pytest

from harmon.evaluate.prompts import load_prompts
from harmon.evaluate.runner import EvalOptions, run_eval
from harmon.pipeline import EditOptions
from harmon.robots import load_robot

PROMPTS = Path(__file__).resolve().parents[1] / "eval" / "text_prompts.jsonl"


def test_the_prompt_file_holds_at_least_forty_checkable_prompts():
    prompts = load_prompts(PROMPTS, tuple(load_robot("gr1t1").spec.keypoints))
    assert len(prompts) >= 40
    assert all(p.preds for p in prompts)


@pytest.mark.slow
def test_every_prompt_does_what_it_says_on_the_gr1(tmp_path):
    run = run_eval(
        PROMPTS, tmp_path / "eval", EvalOptions(robot="gr1t1", edit=EditOptions()), robot=load_robot("gr1t1")
    )
    failed = {r.id: r.failure() for r in run.results if not r.passed}
    assert not failed
