"""Checks that a saved motion's own record waives, with the reason.

The dynamics filter moves the pelvis on purpose (the weight over the stance foot, a ZMP inside the
soles), so a motion it changed sits centimetres away from the human rebuilt by ``harmon check``
(which knows only ``human_motion.npy``, not the filter's moved targets). Its global keypoint error
is still measured and shown; it is judged by the pelvis-relative error, which the filter does not
change, instead of failing for a shift the motion needs.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

GLOBAL_KEYPOINTS = "tracking.keypoint_mean_cm"


def waived_by_report(report: Path) -> dict[str, str]:
    """Metric -> reason for the checks ``report`` (a motion folder's ``report.json``) waives; empty
    when there is no readable report."""
    try:
        return waived_by_dynamics(json.loads(report.read_text()).get("retarget", {}).get("dynamics"))
    except (OSError, ValueError, AttributeError):
        return {}


def waived_by_dynamics(dynamics: Any) -> dict[str, str]:
    """Metric -> reason for the checks that what the dynamics filter did (``report.json`` ->
    ``retarget.dynamics``) waives; empty when it did not move the pelvis."""
    try:
        shift = float(dynamics.get("pelvis_shift_max_cm") or 0.0) if dynamics.get("applied") else 0.0
    except (TypeError, ValueError, AttributeError):
        return {}
    if shift <= 0.0:
        return {}
    reason = (
        f"the dynamics filter moved the pelvis up to {shift:.1f} cm for balance: "
        "judged by tracking.local_mean_cm (pelvis-relative)"
    )
    return {GLOBAL_KEYPOINTS: reason}


__all__ = ["GLOBAL_KEYPOINTS", "waived_by_dynamics", "waived_by_report"]
