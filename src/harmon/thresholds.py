"""When a robot motion is good enough: one table of pass/fail thresholds, read by every stage that judges.

Each row names a metric as ``family.field`` (a field of one of ``harmon.quality``'s metric families),
the side it must be on and the value. ``harmon.quality`` checks every row (``harmon check``,
``report.json``'s ``quality.checks``); the output contract (``harmon.evaluate.contract``) reads the
rows of what it checks too (a sole below the floor, a flight, the share of frames on the floor) and
the retargeter keeps a jump's flight as long as the flight row allows (``harmon.retarget.grounding``),
so no two stages disagree on a number. Documented in README.md, "Motion quality".

A new metric family adds its rows here, one line each; a row whose family a run did not measure is
skipped, never failed.
"""

from __future__ import annotations

from dataclasses import dataclass

from harmon.errors import UnknownNameError

GROUND_HEIGHT = 0.03  # [m] a sole's lowest point this close to the floor touches it (flight, grounded share)


@dataclass(frozen=True)
class Threshold:
    metric: str  # "family.field"
    op: str  # "<=" or ">="
    value: float
    unit: str
    meaning: str


THRESHOLDS: tuple[Threshold, ...] = (
    Threshold("feet.sliding_share", "<=", 0.02, "", "soles in contact moving faster than 0.3 m/s"),
    Threshold("feet.penetration_max_cm", "<=", 2.0, "cm", "deepest sole point below the floor"),
    Threshold("feet.flight_max_s", "<=", 0.5, "s", "longest time with both soles off the floor"),
    Threshold("feet.grounded_share", ">=", 0.5, "", "frames with a sole on the floor"),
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
)


def threshold(metric: str) -> Threshold:
    """The row of ``metric`` ("family.field")."""
    for row in THRESHOLDS:
        if row.metric == metric:
            return row
    raise UnknownNameError("threshold", metric, [t.metric for t in THRESHOLDS])


__all__ = ["GROUND_HEIGHT", "THRESHOLDS", "Threshold", "threshold"]
