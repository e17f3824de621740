"""What a physics run shows, as numbers (``report.json`` -> ``sim``) and as one line.

- ``path_error_cm``: the simulated pelvis on the floor, smoothed like the planned path (Gaussian of
  the locomotion ``smoothing_s``), against the planned path (``locomotion.reference``): at the last
  tick (``final``) and the worst over the run (``worst``);
- ``walked_m``: length of that smoothed pelvis path;
- ``upper_body_rms_deg``: per group, simulated joints against their targets;
- ``legs_rms_deg``: standing ticks only, simulated leg joints against the motion's own;
- ``departure``: standing ticks only, how far the measured centre of mass was from the motion's
  own (anchored on the simulated feet), how long lift-offs waited for balance, and the share of the
  motion in flight (a jump the controller keeps on the floor);
- ``foot_slip_cm``: the largest horizontal drift of a foot during one uninterrupted floor contact;
- ``torque_ratio_max``: per group, the largest motor torque over its URDF effort;
- ``real_time_factor``: simulated seconds per wall-clock second; ``cpu_real_time_factor`` per CPU
  second of the process (the speed on one free core, whatever else the machine runs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d

from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.physics.falls import Fall
from harmon.execute.plan import ExecutionPlan
from harmon.robots.model import RobotModel

UPPER_GROUPS = ("waist", "head", "left_arm", "right_arm", "left_hand", "right_hand")
REPORT_GROUPS = ("legs", *UPPER_GROUPS)


@dataclass(frozen=True)
class RunFacts:
    """What the loop knows besides the recording."""

    fall: Fall | None
    wall_s: float
    cpu_s: float  # CPU seconds of this process (what one core gave the run, whatever else runs)
    steps: int  # footsteps taken by all walks
    walks: int
    kept_standing: int  # walk segments of the plan whose motion never steps, run as standing
    unplanned: int  # walks placo could not plan, stood through
    liftoff_delays: tuple[float, ...]  # [s]
    refused: tuple[tuple[float, dict], ...]  # (time [s], load) of lift-offs the motors could not hold
    flight_share: float
    fallbacks: dict[str, int]
    controlled: tuple[str, ...]  # joints with torque motors, in ``torque_ratio`` order


def physics_report(
    arrays: dict[str, np.ndarray],
    torque_ratio: np.ndarray | None,
    facts: RunFacts,
    plan: ExecutionPlan,
    robot: RobotModel,
    config: PhysicsConfig,
) -> dict:
    """``report.json`` -> ``sim`` for a free-base run (module docstring)."""
    times = arrays["time"]
    n = min(len(times), len(plan.joints.targets))
    path = _path(arrays, plan)
    standing = ~arrays["walking"][:n]
    report = {
        "base": "free",
        "controller": {
            "whole_body": "placo DynamicsSolver: task-space inverse dynamics QP, torque limits = URDF efforts",
            "walking": "placo WalkPatternGenerator: LIPM, ZMP inside the support, swing-foot cubics",
            "rate_hz": round(1.0 / config.timestep, 1),
            "qp_fallbacks": dict(facts.fallbacks),
        },
        "fell": facts.fall is not None,
        "fall_time_s": round(facts.fall.time, 3) if facts.fall else None,
        "fall": facts.fall.as_dict() if facts.fall else None,
        "duration_s": round(float(times[-1]), 3) if len(times) else 0.0,
        "walks": facts.walks,
        "walk_segments_kept_standing": facts.kept_standing,
        "walks_not_planned": facts.unplanned,
        "steps": facts.steps,
        "walked_m": round(path["walked"], 3),
        "path_error_cm": {"final": round(path["final"], 2), "worst": round(path["worst"], 2)},
        "upper_body_rms_deg": _group_rms(robot, arrays["joints"][:n], plan.joints.targets[:n], UPPER_GROUPS),
        "legs_rms_deg": _legs_rms(robot, arrays, standing, n),
        "departure": _departure(arrays, standing, facts, config, n),
        "foot_slip_cm": round(_foot_slip(arrays), 2),
        "torque_ratio_max": _torque_groups(robot, facts.controlled, torque_ratio),
        "real_time_factor": _ratio(float(times[-1]) if len(times) else 0.0, facts.wall_s),
        "cpu_real_time_factor": _ratio(float(times[-1]) if len(times) else 0.0, facts.cpu_s),
    }
    report["outcome"] = outcome_line(report, config)
    return report


def _ratio(simulated: float, seconds: float) -> float | None:
    return round(simulated / seconds, 3) if seconds > 0 and simulated > 0 else None


def _path(arrays: dict[str, np.ndarray], plan: ExecutionPlan) -> dict[str, float]:
    root = arrays["root"][:, :2]
    sigma = plan.locomotion.rate * 0.2
    smooth = gaussian_filter1d(root, sigma, axis=0, mode="nearest") if len(root) > 2 else root
    reference = plan.locomotion.reference[:, :2]
    idx = np.minimum(np.arange(len(smooth)), len(reference) - 1)
    gap = np.linalg.norm(smooth - reference[idx], axis=1)
    final = float(np.linalg.norm(smooth[-1] - reference[-1]))
    walked = float(np.sum(np.linalg.norm(np.diff(smooth, axis=0), axis=1))) if len(smooth) > 1 else 0.0
    return {"final": 100 * final, "worst": 100 * float(gap.max()), "walked": walked}


def _group_rms(robot: RobotModel, sim: np.ndarray, target: np.ndarray, groups: tuple[str, ...]) -> dict[str, float]:
    out = {}
    for group in groups:
        if not robot.spec.groups.get(group) or not len(sim):
            continue
        cols = robot.group_indices(group)
        if len(cols):
            out[group] = round(float(np.rad2deg(np.sqrt(np.mean((sim[:, cols] - target[:, cols]) ** 2)))), 3)
    return out


def _legs_rms(robot: RobotModel, arrays: dict[str, np.ndarray], standing: np.ndarray, n: int) -> float | None:
    wanted = arrays["legs_wanted"][:n][standing]
    if not len(wanted):
        return None
    legs = robot.group_indices("legs")
    sim = arrays["joints"][:n][standing][:, legs]
    return round(float(np.rad2deg(np.sqrt(np.nanmean((sim - wanted) ** 2)))), 3)


def _departure(
    arrays: dict[str, np.ndarray], standing: np.ndarray, facts: RunFacts, config: PhysicsConfig, n: int
) -> dict:
    gap = 100 * np.linalg.norm(arrays["com"][:n, :2] - arrays["com_wanted"][:n, :2], axis=1)[standing]
    gap = gap[np.isfinite(gap)]
    rate = 1.0 / np.median(np.diff(arrays["time"])) if len(arrays["time"]) > 1 else 1.0
    return {
        "com_max_cm": round(float(gap.max()), 2) if len(gap) else None,
        "com_mean_cm": round(float(gap.mean()), 2) if len(gap) else None,
        "com_over_s": round(float(np.count_nonzero(gap > config.departure_com_cm) / rate), 3),
        "liftoff_wait_max_s": round(max(facts.liftoff_delays, default=0.0), 3),
        "liftoffs_delayed": sum(1 for d in facts.liftoff_delays if d > 0.05),
        "liftoffs_refused": [{"time_s": round(t, 3), **load} for t, load in facts.refused],
        "motion_flight_share": round(facts.flight_share, 3),
    }


def _foot_slip(arrays: dict[str, np.ndarray]) -> float:
    feet, touching = arrays["feet"], arrays["touching"]
    worst = 0.0
    for side in range(2):
        start = None
        for k, down in enumerate(touching[:, side]):
            if down and start is None:
                start = k
            elif not down:
                start = None
            if start is not None:
                worst = max(worst, float(np.linalg.norm(feet[k, side, :2] - feet[start, side, :2])))
    return 100 * worst


def _torque_groups(robot: RobotModel, joints: tuple[str, ...], ratio: np.ndarray | None) -> dict[str, float]:
    if ratio is None:
        return {}
    out: dict[str, float] = {}
    for joint, value in zip(joints, ratio, strict=True):
        group = robot.spec.group_of(joint) or "other"
        out[group] = round(max(out.get(group, 0.0), float(value)), 3)
    return {g: out[g] for g in (*REPORT_GROUPS, "other") if g in out}


def departed(report: dict, config: PhysicsConfig) -> str | None:
    """Why a standing run departed from its motion (None: it did not)."""
    dep = report["departure"]
    if dep["liftoffs_refused"]:
        first = dep["liftoffs_refused"][0]
        lifted = "left" if first["foot"] == "right" else "right"
        return (
            f"kept the {lifted} foot down: standing on the {first['foot']} needs {first['ratio']:.2f}x "
            f"the effort of {first['joint']}"
        )
    if dep["com_max_cm"] is not None and dep["com_over_s"] > 0.2:
        return f"centre of mass kept up to {dep['com_max_cm']:.0f} cm from the motion's"
    if report["legs_rms_deg"] is not None and report["legs_rms_deg"] > config.departure_legs_deg:
        return f"legs {report['legs_rms_deg']:.0f} deg RMS from the motion's"
    if dep["liftoff_wait_max_s"] >= config.liftoff_wait_s - 1e-6:
        return "a foot could not lift: the centre of mass never reached the other sole"
    if dep["motion_flight_share"] > 0.02:
        return f"kept on the floor through the motion's flight ({100 * dep['motion_flight_share']:.0f} % of it)"
    return None


def outcome_line(report: dict, config: PhysicsConfig) -> str:
    """The run in one line: "stood", "walked 2.1 m, path error 6 cm", "fell at 3.2 s: torso tilt"."""
    if report["fell"]:
        return f"fell at {report['fall']['time_s']:.1f} s: {report['fall']['reason']}"
    parts = []
    if report["walks"]:
        parts.append(f"walked {report['walked_m']:.1f} m, path error {report['path_error_cm']['final']:.0f} cm")
    if report["walks_not_planned"]:
        parts.append(f"stood through {report['walks_not_planned']} walk(s) the pattern generator could not plan")
    why = departed(report, config)
    if why:
        parts.append(f"departed from the motion: {why}")
    return "; ".join(parts) if parts else "stood"
