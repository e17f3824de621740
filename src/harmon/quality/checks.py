"""Every threshold of the table (``harmon.thresholds``) against a motion's quality metrics.

A motion passes a check when the metric is on the right side of the threshold. Metrics that cannot
be computed (no human for the tracking family, a family not measured) are skipped, never failed.
"""

from __future__ import annotations

import operator
from dataclasses import dataclass
from typing import Any

from harmon.thresholds import THRESHOLDS, Threshold

OPERATORS = {"<=": operator.le, ">=": operator.ge}


@dataclass(frozen=True)
class Check:
    threshold: Threshold
    value: float | None  # None: not measured
    passed: bool | None  # None: skipped

    def as_dict(self) -> dict[str, Any]:
        t = self.threshold
        return {
            "metric": t.metric,
            "value": self.value,
            "op": t.op,
            "threshold": t.value,
            "unit": t.unit,
            "passed": self.passed,
        }


def run_checks(metrics: dict[str, dict[str, Any] | None]) -> list[Check]:
    """Every threshold against ``metrics`` (family -> field -> value; a family may be None)."""
    out = []
    for t in THRESHOLDS:
        family, field = t.metric.split(".")
        values = metrics.get(family)
        value = None if values is None else values.get(field)
        if value is None:
            out.append(Check(t, None, None))
            continue
        out.append(Check(t, float(value), bool(OPERATORS[t.op](float(value), t.value))))
    return out


__all__ = ["THRESHOLDS", "Check", "Threshold", "run_checks"]
