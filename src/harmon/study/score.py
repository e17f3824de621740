"""The paper's table from a study's answers.

For each rater's last answer to each item (an "assessment" of every clip of the item):

- normalized score of a mode = (marks given to its clips, one per aspect marked as matching)
  / (3 x the number of its clips assessed), in %; per aspect the same with one mark per clip;
- favoured share of a mode = (assessments in which its clip was among those chosen as fitting the
  description best) / (assessments of items showing it), in %; several clips may be chosen;
- relative to harmon = favoured share / harmon's favoured share (the appendix's last column).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from harmon.study.spec import ASPECT_KEYS, Study


@dataclass(frozen=True)
class ModeScore:
    mode: str
    assessed: int  # clips of this mode that were scored
    normalized: float  # [%]
    aspects: dict[str, float]  # aspect -> [%]
    favoured: float  # [%]
    relative: float | None  # favoured / harmon's favoured, None without harmon


@dataclass(frozen=True)
class StudyScore:
    modes: tuple[ModeScore, ...]
    raters: int
    items: int  # items answered at least once
    total_items: int
    answers: int  # (rater, item) assessments counted

    def to_dict(self) -> dict[str, Any]:
        return {
            "raters": self.raters,
            "items": self.items,
            "total_items": self.total_items,
            "answers": self.answers,
            "modes": [m.__dict__ for m in self.modes],
        }


def score_study(study: Study, latest: dict[tuple[str, str], dict[str, Any]]) -> StudyScore:
    """Scores of ``study`` from the last answer of each (rater, item)."""
    marks = {m: dict.fromkeys(ASPECT_KEYS, 0) for m in study.modes}
    assessed = dict.fromkeys(study.modes, 0)
    chosen = dict.fromkeys(study.modes, 0)
    counted = []
    for (_, item_id), answer in latest.items():
        item = study.item(item_id)
        if item is None:
            continue
        counted.append(answer)
        for clip in item.clips:
            scores = answer["scores"].get(clip.clip)
            if scores is None or clip.mode not in assessed:
                continue
            assessed[clip.mode] += 1
            for aspect in ASPECT_KEYS:
                marks[clip.mode][aspect] += bool(scores.get(aspect))
            chosen[clip.mode] += clip.clip in answer["best"]

    def pct(num: float, den: float) -> float:
        return round(100.0 * num / den, 1) if den else 0.0

    favoured = {m: pct(chosen[m], assessed[m]) for m in study.modes}
    base = favoured.get("harmon")
    rows = tuple(
        ModeScore(
            mode=m,
            assessed=assessed[m],
            normalized=pct(sum(marks[m].values()), len(ASPECT_KEYS) * assessed[m]),
            aspects={a: pct(marks[m][a], assessed[m]) for a in ASPECT_KEYS},
            favoured=favoured[m],
            relative=round(100.0 * favoured[m] / base, 1) if base else None,
        )
        for m in study.modes
    )
    return StudyScore(
        modes=rows,
        raters=len({r for r, _ in latest}),
        items=len({a["item"] for a in counted}),
        total_items=len(study.items),
        answers=len(counted),
    )
