"""Which frames of a motion to show: the moments where the action is, not equal intervals.

``equal`` spaces the frames evenly (first and last included), as the editing agents of the paper
see them. ``action`` (the default of the render files) puts them where the motion happens:

- with a motion plan (``plan.json`` of the composer: body actions, head cues, hand cues, each with
  a start and end time [s]), each action gets the frame of its interval where its body part is
  furthest from its pose at frame 0: a nod at the deepest nod, a wave with the arm up;
- then (and without a plan, first) the peaks of joint motion: for each joint group of the robot
  (head, arms, hands, legs, waist) that moves more than ``MIN_MOTION``, the frames where it is
  furthest from frame 0, taken in turn from the group that moves most.

Frames closer than ``min_gap`` are merged; slots still left are filled at equal intervals in the
largest gaps. Each frame carries a short reason ("wave", "peak of head motion", "even spacing").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.signal import find_peaks

from harmon.errors import UnknownNameError
from harmon.io.plan_file import plan_entries
from harmon.render.grid import sample_frame_indices
from harmon.robots.model import RobotModel
from harmon.robots.spec import HAND_GROUPS
from harmon.types import RobotMotion

SAMPLINGS: tuple[str, ...] = ("action", "equal")
MIN_MOTION = np.radians(3.0)  # [rad] a group moving less than this is not an action
HEAD_GROUPS = ("head",)


@dataclass(frozen=True)
class Keyframes:
    """Sampled frames in time order, with why each was chosen."""

    indices: tuple[int, ...]  # motion frame indices, ascending
    reasons: tuple[str, ...]  # one per index
    sampling: str  # action | equal
    source: str  # plan | joint-peaks | equal


def check_sampling(sampling: str) -> str:
    if sampling not in SAMPLINGS:
        raise UnknownNameError("frame sampling", sampling, SAMPLINGS)
    return sampling


def group_deviation(motion: RobotMotion, robot: RobotModel, joints: tuple[str, ...]) -> np.ndarray:
    """(T,) [rad] Euclidean distance of ``joints`` from their positions at frame 0."""
    cols = [motion.joint_index(j) for j in joints if j in motion.joint_names]
    if not cols:
        return np.zeros(motion.num_frames)
    q = motion.joint_pos[:, cols]
    return np.linalg.norm(q - q[0], axis=1)


def _part_groups(robot: RobotModel, part: str) -> tuple[str, ...]:
    groups = robot.spec.groups
    if part == "head":
        return tuple(g for g in HEAD_GROUPS if g in groups)
    if part == "hands":
        return tuple(g for g in HAND_GROUPS if g in groups)
    if part in groups:
        return (part,)
    return tuple(g for g in groups if g not in HAND_GROUPS)  # body actions: everything but fingers


def _joints(robot: RobotModel, groups: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(j for g in groups for j in robot.spec.groups[g])


def _plan_candidates(motion: RobotMotion, robot: RobotModel, plan: dict[str, Any]) -> list[tuple[int, str]]:
    out = []
    for entry in plan_entries(plan):
        part = f"{entry.side}_hand" if entry.lane == "hands" and entry.side in ("left", "right") else entry.lane
        lo = int(np.clip(round(entry.start * motion.fps), 0, motion.num_frames - 1))
        hi = int(np.clip(round(entry.end * motion.fps), lo, motion.num_frames - 1))
        signal = group_deviation(motion, robot, _joints(robot, _part_groups(robot, part)))
        out.append((lo + int(np.argmax(signal[lo : hi + 1])), entry.kind))
    return out


def _peak_candidates(motion: RobotMotion, robot: RobotModel, min_gap: int) -> list[tuple[int, str]]:
    per_group = []
    for group, joints in robot.spec.groups.items():
        signal = group_deviation(motion, robot, tuple(joints))
        top = float(signal.max(initial=0.0))
        if top < MIN_MOTION:
            continue
        peaks, _ = find_peaks(np.concatenate([[0.0], signal, [0.0]]), prominence=0.25 * top, distance=min_gap)
        peaks = peaks - 1
        order = peaks[np.argsort(-signal[peaks])]
        per_group.append((top, [(int(p), f"peak of {group.replace('_', ' ')} motion") for p in order]))
    per_group.sort(key=lambda g: -g[0])
    out: list[tuple[int, str]] = []
    rank = 0
    while any(rank < len(c) for _, c in per_group):  # round robin: the best peak of every group first
        out.extend(c[rank] for _, c in per_group if rank < len(c))
        rank += 1
    return out


def _fill(chosen: dict[int, str], n: int, num_frames: int, min_gap: int) -> None:
    """Add equally spaced frames in the largest gaps until ``n`` frames are chosen."""
    for index in sample_frame_indices(num_frames, max(n, 2)):
        if len(chosen) >= n:
            return
        if all(abs(index - c) >= min_gap for c in chosen):
            chosen[index] = "even spacing"
    while len(chosen) < n:  # gaps smaller than min_gap: the middle of the largest one
        edges = sorted({0, num_frames - 1, *chosen})
        gaps = np.diff(edges)
        k = int(np.argmax(gaps))
        middle = edges[k] + int(gaps[k]) // 2
        if middle in chosen or gaps[k] < 2:
            break
        chosen[middle] = "even spacing"


def select_frames(
    motion: RobotMotion,
    n: int,
    *,
    sampling: str = "action",
    plan: dict[str, Any] | None = None,
    robot: RobotModel,
) -> Keyframes:
    """``n`` frames of ``motion`` chosen by ``sampling`` (see the module docstring)."""
    check_sampling(sampling)
    equal = sample_frame_indices(motion.num_frames, n)
    if sampling == "equal" or motion.num_frames <= n:
        return Keyframes(tuple(equal), tuple("even spacing" for _ in equal), "equal", "equal")
    min_gap = max(1, motion.num_frames // (3 * n))
    planned = _plan_candidates(motion, robot, plan) if plan else []
    source = "plan" if planned else "joint-peaks"
    candidates = planned + _peak_candidates(motion, robot, min_gap)  # the plan first, then joint peaks
    chosen: dict[int, str] = {}
    for index, reason in candidates:
        if len(chosen) >= n:
            break
        near = [c for c in chosen if abs(c - index) < min_gap]
        if near:  # two planned actions at one moment share the frame; a joint peak adds nothing
            if not reason.startswith("peak of") and reason not in chosen[near[0]].split(", "):
                chosen[near[0]] += f", {reason}"
            continue
        chosen[index] = reason
    _fill(chosen, n, motion.num_frames, min_gap)
    indices = sorted(chosen)
    while len(indices) < n:  # very short motions: repeat the last frame
        indices.append(indices[-1])
    return Keyframes(tuple(indices), tuple(chosen[i] for i in indices), "action", source)
