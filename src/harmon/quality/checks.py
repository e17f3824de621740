"""Pass/fail thresholds of the quality metrics (documented in README.md, "Motion quality").

Each threshold names a metric as ``family.field``; a motion passes a check when the metric is on
the right side of the threshold. Metrics that cannot be computed (no human for the tracking family)
are skipped, never failed.
"""

from __future__ import annotations

import operator
from dataclasses import dataclass
from typing import Any

OPERATORS = {"<=": operator.le, ">=": operator.ge}


@dataclass(frozen=True)
class Threshold:
    metric: str  # "family.field"
    op: str  # "<=" or ">="
    value: float
    unit: str
    meaning: str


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


THRESHOLDS: tuple[Threshold, ...] = (
    Threshold("feet.sliding_share", "<=", 0.02, "", "soles in contact moving faster than 0.3 m/s"),
    Threshold("feet.penetration_max_cm", "<=", 1.0, "cm", "deepest sole corner below the floor"),
    Threshold("collision.share", "<=", 0.05, "", "frames with non-adjacent links 5 mm into each other"),
    Threshold("collision.max_depth_cm", "<=", 3.0, "cm", "deepest self-collision"),
    Threshold("joints.position_violations", "<=", 0, "", "samples outside the URDF position limits"),
    Threshold("joints.velocity_violations", "<=", 0, "", "samples faster than the URDF velocity limits"),
    Threshold(
        "joints.acceleration_spike_share", "<=", 0.05, "", "frames where a joint's speed jumps by half its limit"
    ),
    Threshold("tracking.keypoint_mean_cm", "<=", 4.0, "cm", "robot frames against the fitted human"),
    Threshold("tracking.local_mean_cm", "<=", 4.0, "cm", "the same, pelvis at the origin"),
    Threshold("tracking.limb_angle_mean_deg", "<=", 10.0, "deg", "limb directions against the human"),
    Threshold("balance.com_inside_share", ">=", 0.9, "", "standing frames with the CoM over the feet"),
    Threshold(
        "dynamics.external_force_mean_pct", "<=", 5.0, "%", "push from outside the feet cannot give, of body weight"
    ),
    Threshold("dynamics.zmp_outside_share", "<=", 0.1, "", "contact frames with the ZMP outside the support polygon"),
    Threshold("dynamics.flight_ballistic_error_cm", "<=", 3.0, "cm", "CoM in flight off its ballistic arc"),
)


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
