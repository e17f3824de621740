"""Dynamics of robot motions: inverse dynamics, contacts and support polygons, and the filter that
makes a retargeted motion one the robot can perform.

``filter_result`` runs the dynamics filter (``filter``) on a retargeting result; the pieces are
usable alone: ``derivatives`` (smoothed velocities and accelerations), ``wrench`` (RNEA, contact
forces in friction cones), ``contacts`` and ``schedule`` (who stands on what, when), ``support``
(polygons), ``preview`` (ZMP preview control), ``flight`` (ballistic arcs), ``feet`` (plants and
swings), ``legs`` and ``chain`` (the legs solved for the planted feet). Importing this package
is light; the numeric modules load on first use.
"""

from __future__ import annotations

import time
from dataclasses import replace
from typing import TYPE_CHECKING

from harmon.dynamics.config import DynamicsConfig, OnOff

if TYPE_CHECKING:
    from harmon.retarget import RetargetResult
    from harmon.retarget.targets import IkTargets
    from harmon.robots.model import RobotModel
    from harmon.types import RobotMotion

# IK tasks whose frames ride on the pelvis with the upper body: their targets move with it
CARRIED_TASKS = ("pelvis", "l_shoulder", "r_shoulder", "l_elbow", "r_elbow", "l_wrist", "r_wrist")


def filter_result(result: RetargetResult, robot: RobotModel, config: DynamicsConfig | None = None) -> RetargetResult:
    """``result`` with its motion made dynamically consistent (``config.dynamics == "off"``: unchanged).

    The targets follow the re-planned motion: the pelvis and the upper body's position targets move
    with the pelvis, the ankles' go to the planted feet, and the stance is the planned contact
    schedule. The waist, head and arms are then solved again by the IK for those targets on the
    filtered pelvis and legs (``upper_body``: the hands kept off the thighs by the self-collision
    limit), and editing re-solves the upper body on the motion as filtered. ``report["dynamics"]``
    says what changed, ``report["keypoint_error"]`` is the re-solved motion's."""
    import numpy as np

    from harmon.dynamics.filter import filter_motion

    config = config or DynamicsConfig()
    if not config.enabled:
        return replace(result, report={**result.report, "dynamics": {"config": config.as_dict()}})
    stance = np.stack([result.targets.stance["left"], result.targets.stance["right"]], axis=1)
    start = time.perf_counter()
    filtered = filter_motion(result.motion, robot, stance, config)
    seconds = time.perf_counter() - start
    report = {**result.report, "dynamics": {**filtered.summary(), "seconds": seconds, "config": config.as_dict()}}
    if filtered.skipped:
        note = f"the dynamics filter left the motion as it was: {filtered.skipped}"
        return replace(result, report=report, notes=(*result.notes, note))
    positions = dict(result.targets.positions)
    for name in CARRIED_TASKS:
        if name in positions:
            positions[name] = positions[name] + filtered.shift
    for side, ankle in enumerate(("l_ankle", "r_ankle")):
        if ankle in positions:
            positions[ankle] = filtered.feet.pos[:, side].copy()
    stance_now = {"left": filtered.schedule.contact[:, 0].copy(), "right": filtered.schedule.contact[:, 1].copy()}
    targets = replace(result.targets, positions=positions, stance=stance_now)
    return _with_upper_body(result, robot, filtered.motion, targets, report, config.stay_cost)


def _with_upper_body(
    result: RetargetResult, robot: RobotModel, motion: RobotMotion, targets: IkTargets, report: dict, stay: float
) -> RetargetResult:
    """``result`` with the filtered ``motion``, its upper body solved again for ``targets``
    (``harmon.dynamics.upper_body``); if the IK cannot, the motion as it was, with the reason."""
    from harmon.dynamics.upper_body import solve_upper_body_on
    from harmon.retarget.solution import IkFailure

    start = time.perf_counter()
    try:
        upper = solve_upper_body_on(result, robot, motion, targets, stay)
    except IkFailure as exc:
        reason = f"the upper body could not be solved again on the re-planned legs ({exc})"
        record = {**report["dynamics"], "applied": False, "left_as_it_was": reason}
        note = f"the dynamics filter left the motion as it was: {reason}"
        return replace(result, report={**report, "dynamics": record}, notes=(*result.notes, note))
    seconds = time.perf_counter() - start
    record = {**report["dynamics"], "upper_body_frames": upper.frames, "upper_body_seconds": seconds}
    record["seconds"] += seconds
    report = {**report, "dynamics": record, "keypoint_error": upper.keypoint_error}
    return replace(result, motion=upper.motion, targets=targets, report=report, q0=upper.solved.solution.q[0])


__all__ = ["CARRIED_TASKS", "DynamicsConfig", "OnOff", "filter_result"]
