"""Where the solved motion stands: swinging feet lifted out of the floor, soles put on it, and the
whole motion moved so that frame 0 has the pelvis over the origin facing +x.

Sole heights come from the frame placements the IK recorded, so no pass repeats forward kinematics.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from harmon.geometry import matrix_heading, quat_heading, quat_multiply, rot_z, xyzw_to_wxyz, yaw_quat
from harmon.retarget.config import IkConfig
from harmon.retarget.floor import contact_offsets, floor_offsets, lowest_sole, swing_penetration
from harmon.retarget.ik import IkSolution, Retargeter
from harmon.retarget.targets import IkTargets


@dataclass(frozen=True)
class Placed:
    """A solution moved into the motion's world frame."""

    solution: IkSolution  # after the swing passes, before the floor offset
    targets: IkTargets  # floor offset and move included
    root_pos: np.ndarray  # (T, 3) [m]
    root_quat: np.ndarray  # (T, 4) wxyz
    positions: np.ndarray  # (T, F, 3) [m] the IK frames, moved like the root
    floor_offset: np.ndarray  # (T,) [m] lowered from root and targets to meet the floor


def move_targets(targets: IkTargets, yaw: float, origin: np.ndarray) -> IkTargets:
    """Targets shifted by ``-origin`` (3,) [m] then turned by ``-yaw`` [rad] about z."""
    rot = rot_z(-yaw)
    positions = {k: (v - origin) @ rot.T for k, v in targets.positions.items()}
    rotations = {k: np.einsum("ij,tjk->tik", rot, v) for k, v in targets.rotations.items()}
    return replace(targets, positions=positions, rotations=rotations)


def align(targets: IkTargets) -> IkTargets:
    """Rotate and shift all targets so the pelvis is over the origin, facing +x, at frame 0."""
    yaw = float(matrix_heading(targets.rotations["pelvis"][0]))
    return move_targets(targets, yaw, targets.positions["pelvis"][0] * np.array([1.0, 1.0, 0.0]))


def sole_heights(retargeter: Retargeter, solution: IkSolution) -> dict[str, np.ndarray]:
    """Lowest sole corner height (T,) [m] of each foot, from the solution's frame placements."""
    robot = retargeter.robot
    out = {}
    for side, frame in zip(("left", "right"), robot.spec.foot_frames, strict=True):
        k = solution.frames.index(frame)
        out[side] = lowest_sole(robot, frame, solution.positions[:, k], solution.rotations[:, k])
    return out


def lift_profile(sink: np.ndarray, stance: np.ndarray, fps: float, config: IkConfig) -> np.ndarray:
    """(T,) [m] how much to lift a swinging ankle that would sink ``sink`` (T,) [m]: the sink spread by
    a moving average over ``config.lift_window`` seconds (never below the sink itself) plus the
    margin, zero where the foot is in contact (``stance`` (T,) bool)."""
    half = max(int(round(0.5 * config.lift_window * fps)), 0)  # frames each side of a frame
    width = 2 * half + 1
    lift = np.convolve(np.pad(sink, half, mode="edge"), np.ones(width) / width, mode="valid")
    lift = np.maximum(lift, sink) + config.lift_margin
    return np.where((lift > config.lift_margin + 1e-9) & ~stance, lift, 0.0)  # stance soles stay down


def raise_swing_feet(
    targets: IkTargets, soles: dict[str, np.ndarray], contact: np.ndarray, config: IkConfig
) -> tuple[IkTargets, np.ndarray] | None:
    """Targets with swinging ankles lifted where their sole would sink more than ``swing_tolerance``
    [m] once the motion is lowered by ``contact`` (T,) [m], and the (T,) mask of frames changed; None
    if no foot does."""
    positions = dict(targets.positions)
    changed = np.zeros(targets.num_frames, dtype=bool)
    for side, ankle in (("left", "l_ankle"), ("right", "r_ankle")):
        sink = swing_penetration(soles[side], contact, targets.stance[side])
        if sink.max() <= config.swing_tolerance:
            continue
        lift = lift_profile(sink, targets.stance[side], targets.fps, config)
        positions[ankle] = positions[ankle] + np.outer(lift, [0.0, 0.0, 1.0])
        changed |= lift > 0
    if not changed.any():
        return None
    return replace(targets, positions=positions), changed


def solve_on_floor(
    retargeter: Retargeter, targets: IkTargets, solution: IkSolution
) -> tuple[IkSolution, IkTargets, int]:
    """The solution after at most ``swing_passes`` partial re-solves lifting swinging feet out of the
    floor (its ``steps`` count them all), the targets it tracks, and the number of passes made."""
    config = retargeter.config
    steps = solution.steps
    passes = 0
    for _ in range(config.swing_passes):
        soles = sole_heights(retargeter, solution)
        contact = contact_offsets(
            soles["left"], soles["right"], targets.stance, targets.fps, targets.grounded, config.contact_smoothing
        )
        raised = raise_swing_feet(targets, soles, contact, config)
        if raised is None:
            break
        targets, changed = raised
        solution = retargeter.resolve(targets, solution, changed, q0=solution.q[0])
        steps += solution.steps
        passes += 1
    return replace(solution, steps=steps), targets, passes


def place(retargeter: Retargeter, targets: IkTargets, solution: IkSolution) -> Placed:
    """Lower the motion so the soles in contact touch the floor, then move frame 0 to the origin."""
    soles = sole_heights(retargeter, solution)
    smoothing = retargeter.config.contact_smoothing
    offset = floor_offsets(soles["left"], soles["right"], targets.stance, targets.fps, targets.grounded, smoothing)
    down = np.outer(offset, [0.0, 0.0, 1.0])
    root_pos = solution.q[:, :3] - down
    root_quat = xyzw_to_wxyz(solution.q[:, 3:7])
    root_quat = root_quat / np.linalg.norm(root_quat, axis=1, keepdims=True)
    positions = solution.positions - down[:, None, :]
    targets = replace(targets, positions={k: v - down for k, v in targets.positions.items()})
    yaw = float(quat_heading(root_quat[0]))
    origin = root_pos[0] * np.array([1.0, 1.0, 0.0])
    turn = rot_z(-yaw)
    return Placed(
        solution=solution,
        targets=move_targets(targets, yaw, origin),
        root_pos=(root_pos - origin) @ turn.T,
        root_quat=quat_multiply(yaw_quat(-yaw), root_quat),
        positions=(positions - origin) @ turn.T,
        floor_offset=offset,
    )


__all__ = [
    "Placed",
    "align",
    "lift_profile",
    "move_targets",
    "place",
    "raise_swing_feet",
    "sole_heights",
    "solve_on_floor",
]
