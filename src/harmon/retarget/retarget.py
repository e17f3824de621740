"""Retargeting: a human motion becomes a robot motion with the same meaning."""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from harmon.cues import ContactCue, contact_frames
from harmon.retarget import grounding
from harmon.retarget.config import IkConfig
from harmon.retarget.ik import IkSolution, Retargeter
from harmon.retarget.placement import align, place, solve_on_floor
from harmon.retarget.shape_fit import ShapeFit, fit_segments
from harmon.retarget.targets import IkTargets, build_targets
from harmon.robots.model import RobotModel
from harmon.types import HumanMotion, RobotMotion

log = logging.getLogger(__name__)

# keypoint-error groups: group -> SMPL joints whose robot frames are compared with their targets
ERROR_GROUPS: dict[str, tuple[str, ...]] = {
    "pelvis": ("pelvis",),
    "legs": ("l_knee", "r_knee", "l_ankle", "r_ankle"),
    "left_arm": ("l_shoulder", "l_elbow", "l_wrist"),
    "right_arm": ("r_shoulder", "r_elbow", "r_wrist"),
}


@dataclass(frozen=True)
class RetargetResult:
    motion: RobotMotion
    targets: IkTargets  # in the motion's world frame, floor correction included
    fit: ShapeFit
    report: dict = field(default_factory=dict)
    q0: np.ndarray | None = None  # (nq,) reduced configuration at frame 0, for re-solving
    floor_offset: np.ndarray | None = None  # (T,) [m] lowered from root and targets to meet the floor
    notes: tuple[str, ...] = ()  # one line each: what retargeting had to change (a floating body lowered)
    config: IkConfig = field(default_factory=IkConfig)  # the IK config it was solved with: re-solves use it

    def raw_targets(self) -> IkTargets:
        """The targets before the floor correction (what IK was asked to track)."""
        if self.floor_offset is None:
            return self.targets
        up = np.outer(self.floor_offset, [0.0, 0.0, 1.0])
        return replace(self.targets, positions={k: v + up for k, v in self.targets.positions.items()})


def expand(robot: RobotModel, solution: IkSolution) -> np.ndarray:
    """(T, J) the full joint matrix of a solution: locked joints at zero, mimic joints by their rule."""
    joint_pos = np.zeros((len(solution.q), len(robot.joint_names)))
    joint_pos[:, robot.indices(solution.joint_names)] = solution.q[:, 7:]
    return robot.apply_mimic(robot.clip(joint_pos))


def keypoint_errors(positions: dict[str, np.ndarray], targets: IkTargets) -> dict:
    """Distances [cm] between robot frames ``positions`` (SMPL joint -> (T, 3) [m]) and their targets."""
    err = {n: 100.0 * np.linalg.norm(p - targets.positions[n], axis=-1) for n, p in positions.items()}
    groups = {}
    for group, joints in ERROR_GROUPS.items():
        tracked = [err[j] for j in joints if j in err]  # a config may leave a joint without a position task
        if tracked:
            e = np.concatenate(tracked)
            groups[group] = {"mean_cm": float(e.mean()), "max_cm": float(e.max())}
    every = np.concatenate(list(err.values()))
    return {"mean_cm": float(every.mean()), "max_cm": float(every.max()), "groups": groups}


def swing_lift(before: IkTargets, after: IkTargets) -> dict:
    """JSON record of how far the floor passes lifted each swinging ankle: frames, seconds, most [cm]."""
    out = {}
    for side, ankle in (("left", "l_ankle"), ("right", "r_ankle")):
        lift = after.positions[ankle][:, 2] - before.positions[ankle][:, 2]  # (T,) [m]
        lifted = lift > 1e-9
        out[side] = {
            "frames": int(lifted.sum()),
            "seconds": float(lifted.sum() / after.fps),
            "max_cm": float(100.0 * lift.max()) if len(lift) else 0.0,
        }
    return out


def frame_positions(retargeter: Retargeter, positions: np.ndarray, names: list[str]) -> dict[str, np.ndarray]:
    """SMPL joint -> (T, 3) [m] from the IK's frame placements ``positions`` (T, F, 3)."""
    frames = retargeter.kinematics.frames
    return {n: positions[:, frames.index(retargeter.frames[n])] for n in names}


def retarget(
    human: HumanMotion,
    robot: RobotModel,
    *,
    fit: ShapeFit | None = None,
    progress: Callable[[int, int], None] | None = None,
    config: IkConfig | None = None,
    contacts: tuple[ContactCue, ...] = (),
) -> RetargetResult:
    """Fit the human to the robot (segment lengths unless ``fit`` is given), then IK every frame;
    ``contacts`` (the description's: a clap, hands on the hips) may touch over their intervals."""
    model = robot
    config = config or IkConfig()
    t0 = time.perf_counter()
    fit = fit or fit_segments(human, model, config)
    built = align(build_targets(fit.human, model, config))
    built = replace(built, touching=contact_frames(contacts, built.num_frames, built.fps))
    t_fit = time.perf_counter() - t0
    retargeter = get_retargeter(model, config)
    t1 = time.perf_counter()
    solution = retargeter.solve(built, progress=progress)
    solution, targets, passes = solve_on_floor(retargeter, built, solution)
    placed = place(retargeter, targets, solution)
    t_ik = time.perf_counter() - t1
    motion = model.make_motion(
        human.fps, expand(model, solution), placed.root_pos, placed.root_quat, text=human.text, source=human.source
    )
    names = list(config.position_costs)
    report = {
        "frames": motion.num_frames,
        "fps": motion.fps,
        "seconds": {"shape_fit": t_fit, "ik": t_ik},
        "ik_frames_per_second": motion.num_frames / max(t_ik, 1e-9),
        "ik_steps": solution.steps,
        "swing_passes": passes,
        "swing_lift": swing_lift(built, targets),
        "ik_config": config.as_dict(),
        "contacts": [{"parts": list(c.parts), "start": c.start, "end": c.end} for c in contacts],
        "shape_fit": fit.summary(),
        "keypoint_error": keypoint_errors(frame_positions(retargeter, placed.positions, names), placed.targets),
        "stance_share": {k: float(v.mean()) for k, v in placed.targets.stance.items()},
    }
    lowered = targets.lowered if targets.lowered is not None else np.zeros(motion.num_frames)
    report["floating"] = f = grounding.summary(lowered, motion.fps)
    notes: tuple[str, ...] = ()
    if lowered.any():
        notes = (
            f"the human motion floated: its body was lowered by up to {f['max_cm']:.1f} cm over {f['seconds']:.1f} s",
        )
    return RetargetResult(
        motion=motion,
        targets=placed.targets,
        fit=fit,
        report=report,
        q0=solution.q[0],
        floor_offset=placed.floor_offset,
        notes=notes,
        config=config,
    )


_RETARGETERS: dict[tuple[str, str], Retargeter] = {}


def get_retargeter(model: RobotModel, config: IkConfig | None = None) -> Retargeter:
    """One Retargeter per robot model (by identity), configuration and process (building the reduced
    model takes a moment)."""
    config = config or IkConfig()
    key = (model.identity, json.dumps(config.as_dict(), sort_keys=True))
    if key not in _RETARGETERS:
        _RETARGETERS[key] = Retargeter(model, config)
    return _RETARGETERS[key]


__all__ = ["RetargetResult", "expand", "get_retargeter", "keypoint_errors", "retarget", "swing_lift"]
