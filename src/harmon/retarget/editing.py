"""The editing stage's entry points into the IK: wrist offsets re-solve the upper body, nothing else.

``resolve_upper_body`` solves the waist, head and arms of a motion again on its own base and legs
(the dynamics filter's re-planned pelvis and legs). ``adjust_wrists`` moves the wrist targets and
solves the waist, head and arms again only where an offset is non-zero (each edited run continues until it rejoins the motion), with the floating base
and the legs kept exactly. ``with_upper_body`` gives a result whose upper-body targets are those
of another upper body (the static T pose of the vlm-only baseline), so that editing starts there.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np

from harmon.geometry import wxyz_to_xyzw
from harmon.retarget.ik import IkSolution, Retargeter
from harmon.retarget.retarget import RetargetResult, expand, frame_positions, get_retargeter, keypoint_errors
from harmon.retarget.targets import IkTargets
from harmon.robots.model import RobotModel
from harmon.types import RobotMotion

SIDES = {"left": "l_wrist", "right": "r_wrist"}
MOVED = 1e-12  # [m] an offset smaller than this leaves its frame as it is


def reduced_q(model: RobotModel, retargeter: Retargeter, motion: RobotMotion) -> np.ndarray:
    """(T, nq) configurations of the IK's reduced model for a robot motion."""
    q = np.empty((motion.num_frames, retargeter.model.nq))
    q[:, :3] = motion.root_pos
    q[:, 3:7] = wxyz_to_xyzw(motion.root_quat)
    q[:, 7:] = model.reorder(motion)[:, model.indices(retargeter.joint_names)]
    return q


def adjust_wrists(result: RetargetResult, wrist_offsets: dict[str, np.ndarray], *, robot: RobotModel) -> RetargetResult:
    """Re-solve the upper body with the wrist targets moved by ``wrist_offsets``, all else unchanged.

    ``wrist_offsets`` maps "left" / "right" (or "l_wrist" / "r_wrist") to (T, 3) [m] world-frame
    displacements. Frames where every offset is zero keep their joints (unless a run of edited
    frames before them has not rejoined the motion yet). Returns a new result; the input is not
    modified. ``robot`` is the model ``result`` was solved on.
    """
    model = robot
    targets = result.targets
    changed = np.zeros(result.motion.num_frames, dtype=bool)
    for side, delta in wrist_offsets.items():
        delta = np.asarray(delta, dtype=float)
        targets = targets.offset(SIDES.get(side, side), delta)
        changed |= np.any(np.abs(delta) > MOVED, axis=1)
    retargeter = get_retargeter(model, result.config)  # the config the motion was retargeted with
    start = time.perf_counter()
    solved = resolve_upper_body(model, retargeter, result.motion, targets, changed)
    t_ik = time.perf_counter() - start
    report = dict(result.report)
    report["keypoint_error"] = solved.keypoint_error(retargeter, targets)
    report["seconds"] = {**report.get("seconds", {}), "ik": t_ik}
    report["edited_frames"] = int(changed.sum())
    return replace(result, motion=solved.motion, targets=targets, report=report, q0=solved.hold[0])


@dataclass(frozen=True)
class UpperBodySolve:
    """A motion whose waist, head and arms were solved again on its own base and legs."""

    motion: RobotMotion  # the new motion: base, legs and fingers as they were
    solution: IkSolution  # the IK's, on its reduced model
    hold: np.ndarray  # (T, nq) the reduced configurations of the motion it came from

    def keypoint_error(self, retargeter: Retargeter, targets: IkTargets) -> dict:
        """``keypoint_errors`` of the solution's frames against ``targets`` (report.json's record)."""
        names = list(retargeter.config.position_costs)
        return keypoint_errors(frame_positions(retargeter, self.solution.positions, names), targets)


def resolve_upper_body(
    model: RobotModel,
    retargeter: Retargeter,
    motion: RobotMotion,
    targets: IkTargets,
    changed: np.ndarray | None = None,
    *,
    separate: bool = False,
    stay: float = 0.0,
) -> UpperBodySolve:
    """``motion`` with its waist, head and arms solved again for ``targets`` under every limit of the
    IK (the self-collision limit among them), its floating base and legs kept exactly. With
    ``changed`` (T,) bool only those frames are solved, each run until it rejoins the motion; the
    fingers (locked in the IK) keep their angles. On legs the upper body was not solved with,
    ``separate`` pulls links the legs moved into back out and ``stay`` [cost]/[rad] pulls the body
    joints towards the motion's own (``Retargeter.solve_upper_body``)."""
    hold = reduced_q(model, retargeter, motion)
    if changed is not None and np.all(changed):
        changed = None  # every frame: one sweep, no solution to rejoin
    solution = retargeter.solve_upper_body(targets, hold, changed, separate=separate, stay=stay)
    joint_pos = expand(model, solution)
    keep = np.setdiff1d(np.arange(len(model.joint_names)), model.indices(solution.joint_names))
    joint_pos[:, keep] = model.reorder(motion)[:, keep]
    m = motion
    out = model.make_motion(m.fps, joint_pos, m.root_pos, m.root_quat, text=m.text, source=m.source)
    return UpperBodySolve(out, solution, hold)


def with_upper_body(result: RetargetResult, motion: RobotMotion, *, robot: RobotModel) -> RetargetResult:
    """``result`` with ``motion`` (the same base and legs, another upper body) as its motion, and the IK
    targets of every task the upper body moves placed where ``motion`` puts their frames."""
    model = robot
    retargeter = get_retargeter(model, result.config)
    solution = retargeter.placements(reduced_q(model, retargeter, motion))
    positions = dict(result.targets.positions)
    rotations = dict(result.targets.rotations)
    moved = retargeter.upper_body_tasks()
    for name in moved:
        k = solution.frames.index(retargeter.frames[name])
        if name in positions:
            positions[name] = solution.positions[:, k].copy()
        if name in retargeter.config.orientation_costs:
            rotations[name] = solution.rotations[:, k] @ retargeter.frame_tasks.neutral[name].T
    targets = replace(result.targets, positions=positions, rotations=rotations)
    # q0 None: IK converges on the new upper body at frame 0 instead of starting from the old one
    return replace(result, motion=motion, targets=targets, q0=None)


__all__ = ["UpperBodySolve", "adjust_wrists", "reduced_q", "resolve_upper_body", "with_upper_body"]
