"""Retargeting: a human motion becomes a robot motion with the same meaning."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from harmon.geometry import matrix_heading, quat_heading, quat_multiply, rot_z, wxyz_to_xyzw, xyzw_to_wxyz
from harmon.retarget.floor import contact_offsets, floor_offsets, lowest_sole, swing_penetration
from harmon.retarget.ik import IkSolution, Retargeter
from harmon.retarget.shape_fit import ShapeFit, fit_segments
from harmon.retarget.targets import POSITION_TASKS, IkTargets, build_targets
from harmon.robots.model import RobotModel, load_robot
from harmon.types import HumanMotion, RobotMotion

log = logging.getLogger(__name__)

SWING_PASSES = 4  # extra IK passes lifting swinging feet that dig into the floor
SWING_TOLERANCE = 0.005  # [m]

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

    def raw_targets(self) -> IkTargets:
        """The targets before the floor correction (what IK was asked to track)."""
        if self.floor_offset is None:
            return self.targets
        up = np.outer(self.floor_offset, [0.0, 0.0, 1.0])
        return replace(self.targets, positions={k: v + up for k, v in self.targets.positions.items()})


def _move_targets(targets: IkTargets, yaw: float, origin: np.ndarray) -> IkTargets:
    """Targets shifted by ``-origin`` (3,) [m] then turned by ``-yaw`` [rad] about z."""
    rot = rot_z(-yaw)
    positions = {k: (v - origin) @ rot.T for k, v in targets.positions.items()}
    rotations = {k: np.einsum("ij,tjk->tik", rot, v) for k, v in targets.rotations.items()}
    return replace(targets, positions=positions, rotations=rotations)


def _align(targets: IkTargets) -> IkTargets:
    """Rotate and shift all targets so the pelvis is over the origin, facing +x, at frame 0."""
    yaw = float(matrix_heading(targets.rotations["pelvis"][0]))
    return _move_targets(targets, yaw, targets.positions["pelvis"][0] * np.array([1.0, 1.0, 0.0]))


def _expand(robot: RobotModel, solution: IkSolution) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Root position (T, 3), root quaternion wxyz (T, 4), full joint matrix (T, J)."""
    q = solution.q
    joint_pos = np.zeros((len(q), len(robot.joint_names)))
    joint_pos[:, robot.indices(solution.joint_names)] = q[:, 7:]
    joint_pos = robot.apply_mimic(robot.clip(joint_pos))
    quat = xyzw_to_wxyz(q[:, 3:7])
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    return q[:, :3].copy(), quat, joint_pos


def _keypoint_errors(robot: RobotModel, motion: RobotMotion, targets: IkTargets) -> dict:
    names = list(POSITION_TASKS)
    pos, _ = robot.motion_frames(motion, [robot.spec.retarget_frames[n] for n in names])
    err = {n: 100.0 * np.linalg.norm(pos[:, k] - targets.positions[n], axis=-1) for k, n in enumerate(names)}
    groups = {}
    for group, joints in ERROR_GROUPS.items():
        e = np.concatenate([err[j] for j in joints])
        groups[group] = {"mean_cm": float(e.mean()), "max_cm": float(e.max())}
    every = np.concatenate(list(err.values()))
    return {"mean_cm": float(every.mean()), "max_cm": float(every.max()), "groups": groups}


def _solve_and_place(
    robot: RobotModel,
    retargeter: Retargeter,
    targets: IkTargets,
    q0: np.ndarray | None,
    progress: Callable[[int, int], None] | None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, IkTargets, np.ndarray, np.ndarray, float]:
    start = time.perf_counter()
    solution = retargeter.solve(targets, q0=q0, progress=progress)
    for attempt in range(1 + SWING_PASSES):
        root_pos, root_quat, joint_pos = _expand(robot, solution)
        soles = _soles(robot, root_pos, root_quat, joint_pos)
        contact = contact_offsets(soles["left"], soles["right"], targets.stance, targets.fps)
        raised = _raise_swing_feet(targets, soles, contact)
        if raised is None or attempt == SWING_PASSES:
            break
        # a swinging foot dug into the floor: lift its target and solve again from just before
        targets, changed = raised
        solution = retargeter.solve(targets, q0=q0, reference=solution.q, changed=changed)
    ik_seconds = time.perf_counter() - start
    offset = floor_offsets(soles["left"], soles["right"], targets.stance, targets.fps)
    root_pos[:, 2] -= offset
    shifted = {k: v - np.outer(offset, [0.0, 0.0, 1.0]) for k, v in targets.positions.items()}
    targets = replace(targets, positions=shifted)
    root_pos, root_quat, targets = _snap_to_origin(root_pos, root_quat, targets)
    return root_pos, root_quat, joint_pos, targets, solution.q[0], offset, ik_seconds


def _soles(
    robot: RobotModel, root_pos: np.ndarray, root_quat: np.ndarray, joint_pos: np.ndarray
) -> dict[str, np.ndarray]:
    """Lowest sole corner height (T,) [m] of each foot."""
    fpos, frot = robot.frame_placements(robot.to_q(root_pos, root_quat, joint_pos), list(robot.spec.foot_frames))
    return {"left": lowest_sole(robot, fpos[:, 0], frot[:, 0]), "right": lowest_sole(robot, fpos[:, 1], frot[:, 1])}


def _raise_swing_feet(
    targets: IkTargets, soles: dict[str, np.ndarray], contact: np.ndarray
) -> tuple[IkTargets, np.ndarray] | None:
    """Targets with swinging ankles lifted where they would sink more than 5 mm, and the (T,) mask of
    frames changed; None if no foot sinks."""
    positions = dict(targets.positions)
    changed = np.zeros(targets.num_frames, dtype=bool)
    for side, ankle in (("left", "l_ankle"), ("right", "r_ankle")):
        sink = swing_penetration(soles[side], contact, targets.stance[side])
        if sink.max() <= SWING_TOLERANCE:
            continue
        lift = np.convolve(np.pad(sink, 3, mode="edge"), np.ones(7) / 7, mode="valid")
        lift = np.maximum(lift, sink) + 0.003
        lift = np.where(lift > 0.003 + 1e-9, lift, 0.0)
        positions[ankle] = positions[ankle] + np.outer(lift, [0.0, 0.0, 1.0])
        changed |= lift > 0
    if not changed.any():
        return None
    return replace(targets, positions=positions), changed


def _snap_to_origin(
    root_pos: np.ndarray, root_quat: np.ndarray, targets: IkTargets
) -> tuple[np.ndarray, np.ndarray, IkTargets]:
    """Rigidly move the motion (and its targets) so frame 0 has the pelvis at x = y = 0 facing +x."""
    yaw = float(quat_heading(root_quat[0]))
    origin = root_pos[0] * np.array([1.0, 1.0, 0.0])
    qz = np.array([np.cos(-yaw / 2.0), 0.0, 0.0, np.sin(-yaw / 2.0)])  # wxyz rotation about z
    pos = (root_pos - origin) @ rot_z(-yaw).T
    return pos, quat_multiply(qz, root_quat), _move_targets(targets, yaw, origin)


def retarget(
    human: HumanMotion,
    robot: str | RobotModel = "gr1t1",
    *,
    fit: ShapeFit | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> RetargetResult:
    """Fit the human to the robot (segment lengths unless ``fit`` is given), then IK every frame."""
    model = load_robot(robot) if isinstance(robot, str) else robot
    t0 = time.perf_counter()
    fit = fit or fit_segments(human, model)
    targets = _align(build_targets(fit.human, model))
    t_fit = time.perf_counter() - t0
    retargeter = _retargeter(model)
    root_pos, root_quat, joint_pos, targets, q0, offset, t_ik = _solve_and_place(
        model, retargeter, targets, None, progress
    )
    motion = model.make_motion(human.fps, joint_pos, root_pos, root_quat, text=human.text, source=human.source)
    errors = _keypoint_errors(model, motion, targets)
    report = {
        "frames": motion.num_frames,
        "fps": motion.fps,
        "seconds": {"shape_fit": t_fit, "ik": t_ik},
        "ik_frames_per_second": motion.num_frames / max(t_ik, 1e-9),
        "shape_fit": fit.summary(),
        "keypoint_error": errors,
        "stance_share": {k: float(v.mean()) for k, v in targets.stance.items()},
    }
    return RetargetResult(motion=motion, targets=targets, fit=fit, report=report, q0=q0, floor_offset=offset)


def resolve(result: RetargetResult, wrist_offsets: dict[str, np.ndarray]) -> RetargetResult:
    """Re-solve the upper body with the wrist targets moved by ``wrist_offsets``, all else unchanged.

    ``wrist_offsets`` maps "left" / "right" (or "l_wrist" / "r_wrist") to (T, 3) [m] world-frame
    displacements. The floating base and the legs keep their trajectories exactly (the lower body
    belongs to the locomotion controller); waist, head and arms are solved again. Returns a new
    result; the input is not modified.
    """
    model = load_robot(result.motion.robot)
    targets = result.targets
    for side, delta in wrist_offsets.items():
        joint = {"left": "l_wrist", "right": "r_wrist"}.get(side, side)
        targets = targets.offset(joint, np.asarray(delta, dtype=float))
    retargeter = _retargeter(model)
    old = result.motion
    hold = _reduced_q(model, retargeter, old)
    start = time.perf_counter()
    solution = retargeter.solve(targets, q0=hold[0], hold=hold)
    t_ik = time.perf_counter() - start
    _, _, joint_pos = _expand(model, solution)
    keep = np.setdiff1d(np.arange(len(model.joint_names)), model.indices(solution.joint_names))
    joint_pos[:, keep] = model.reorder(old)[:, keep]  # fingers (locked in IK) as they were
    motion = model.make_motion(old.fps, joint_pos, old.root_pos, old.root_quat, text=old.text, source=old.source)
    report = dict(result.report)
    report["keypoint_error"] = _keypoint_errors(model, motion, targets)
    report["seconds"] = {**report.get("seconds", {}), "ik": t_ik}
    return RetargetResult(
        motion=motion, targets=targets, fit=result.fit, report=report, q0=hold[0], floor_offset=result.floor_offset
    )


def _reduced_q(model: RobotModel, retargeter: Retargeter, motion: RobotMotion) -> np.ndarray:
    """(T, nq) configurations of the IK's reduced model for a robot motion."""
    q = np.empty((motion.num_frames, 7 + len(retargeter.joint_names)))
    q[:, :3] = motion.root_pos
    q[:, 3:7] = wxyz_to_xyzw(motion.root_quat)
    q[:, 7:] = model.reorder(motion)[:, model.indices(retargeter.joint_names)]
    return q


_RETARGETERS: dict[str, Retargeter] = {}


def _retargeter(model: RobotModel) -> Retargeter:
    """One Retargeter per robot model (by identity) and process (building the reduced model takes a moment)."""
    if model.identity not in _RETARGETERS:
        _RETARGETERS[model.identity] = Retargeter(model)
    return _RETARGETERS[model.identity]


__all__ = ["RetargetResult", "resolve", "retarget"]
