"""The study table: normalized score per mode and aspect, favoured share, raters and items."""

from __future__ import annotations

import pytest

from harmon.study.score import score_study
from harmon.study.spec import Clip, Item, Study


def _study():
    items = []
    for n in range(2):
        clips = tuple(
            Clip(clip=f"{k}{n}" + "0" * 10, mode=mode, video=f"media/{k}{n}.mp4", run="runs/x")
            for k, mode in zip("abc", ("harmon", "retarget-only", "vlm-only"), strict=True)
        )
        items.append(Item(id=f"p{n}", text="t", clips=clips))
    return Study.model_validate(
        {
            "schema": "harmon.study/1",
            "prompts": "p",
            "modes": ["harmon", "retarget-only", "vlm-only"],
            "robot": "gr1t1",
            "seed": 0,
            "items": items,
        }
    )


def _answer(rater, n, marks, best):
    scores = {
        f"{k}{n}" + "0" * 10: dict(zip(("head_fingers", "arms", "body"), m, strict=True))
        for k, m in zip("abc", marks, strict=True)
    }
    return {"rater": rater, "item": f"p{n}", "scores": scores, "best": [f"{k}{n}" + "0" * 10 for k in best]}


def test_the_paper_formula_on_two_raters_and_two_items():
    study = _study()
    full, arms_only, nothing = (True, True, True), (False, True, False), (False, False, False)
    latest = {
        ("ann", "p0"): _answer("ann", 0, (full, arms_only, nothing), "a"),
        ("ann", "p1"): _answer("ann", 1, (full, full, nothing), "ab"),
        ("bob", "p0"): _answer("bob", 0, ((True, True, False), arms_only, arms_only), "a"),
    }
    result = score_study(study, latest)
    rows = {m.mode: m for m in result.modes}
    assert (result.raters, result.items, result.total_items, result.answers) == (2, 2, 2, 3)
    assert rows["harmon"].normalized == pytest.approx(100 * 8 / 9, abs=0.05)  # 3 + 3 + 2 marks of 9
    assert rows["retarget-only"].normalized == pytest.approx(100 * 5 / 9, abs=0.05)
    assert rows["vlm-only"].normalized == pytest.approx(100 * 1 / 9, abs=0.05)
    assert rows["harmon"].aspects == {"head_fingers": 100.0, "arms": 100.0, "body": pytest.approx(66.7)}
    assert rows["harmon"].favoured == 100.0 and rows["retarget-only"].favoured == pytest.approx(33.3)
    assert rows["retarget-only"].relative == pytest.approx(33.3) and rows["vlm-only"].favoured == 0.0


def test_no_answers_give_zeros_not_errors():
    result = score_study(_study(), {})
    assert result.answers == 0 and all(m.normalized == 0.0 and m.favoured == 0.0 for m in result.modes)
    assert result.modes[1].relative is None
