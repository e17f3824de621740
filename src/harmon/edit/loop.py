"""The judge/adjust loop (paper Sec. 3.2, iterative motion adjustment).

Round 0 judges the starting body (or arrives already judged, ``first``: the editing stage asks it
at the same time as the head and fingers agents, on the arms alone). While the judge is not satisfied and fewer than
``MAX_ROUNDS`` adjustments were made, the adjust agent gives wrist commands at the sampled
frames; they become smooth offsets of the wrist IK targets (everything else unchanged), IK
re-solves the body, the result is rendered and judged again. Offsets of later rounds add to
those of earlier ones. Each round records the verdict, the commands and the wrist displacement
achieved at each sampled frame [cm].
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from typing import Any

import numpy as np

from harmon.agents.ask import Recorder
from harmon.agents.backend import Image, ModelBackend
from harmon.agents.commands import Primitives
from harmon.agents.observation import SIDES, Observation, observe
from harmon.agents.roles import adjust, judge
from harmon.agents.schemas import JudgeAnswer
from harmon.edit.primitives import sampled_offsets
from harmon.edit.timeline import offset_curves
from harmon.retarget import RetargetResult, adjust_wrists
from harmon.robots import RobotModel
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

MAX_ROUNDS = 2  # adjustment rounds, as in the paper

Render = Callable[[RobotMotion, str], tuple[list[Image], Image | None]]  # (motion, name) -> frames, grid
Dress = Callable[[RobotMotion], RobotMotion]  # body -> body with head and fingers, as rendered


@dataclass(frozen=True)
class Judged:
    """A judge's verdict and what it was shown."""

    verdict: JudgeAnswer
    observation: Observation  # keypoints at the sampled frames
    images: list[Image]  # the sampled frames (empty for backends that need no pictures)


def judge_motion(
    shown: RobotMotion,
    name: str,
    round_index: int,
    *,
    text: str,
    backend: ModelBackend,
    robot: RobotModel,
    render: Render,
    frames: int,
    recorder: Recorder | None,
) -> Judged:
    """Render ``shown`` into ``edit/NAME`` and ask the judge of round ``round_index``."""
    obs = observe(shown, robot, frames)
    images, _ = render(shown, name)
    return Judged(judge(backend, text, obs, images, round_index, recorder), obs, images)


@dataclass(frozen=True)
class LoopResult:
    result: RetargetResult  # the final body's IK result
    rounds: list[dict[str, Any]] = field(default_factory=list)  # one record per judge call
    success: bool = False  # the last verdict
    adjusted: bool = False  # at least one adjustment was applied


def _displacement_cm(before: Observation, after: Observation) -> dict[str, list[float]]:
    return {
        side: np.round(
            100 * np.linalg.norm(after.world[f"{side}_hand"] - before.world[f"{side}_hand"], axis=1), 1
        ).tolist()
        for side in SIDES
    }


def adjust_loop(
    start: RetargetResult,
    *,
    text: str,
    backend: ModelBackend,
    robot: RobotModel,
    dress: Dress,
    render: Render,
    frames: int = 4,
    primitives: Primitives = "fixed",
    recorder: Recorder | None = None,
    max_rounds: int = MAX_ROUNDS,
    on_step: Callable[[], None] | None = None,
    first: Judged | None = None,
) -> LoopResult:
    """Judge, adjust, re-solve, re-render, until the judge agrees or ``max_rounds`` adjustments."""
    current = start
    offsets = {side: np.zeros((start.motion.num_frames, 3)) for side in SIDES}
    rounds: list[dict[str, Any]] = []
    success = adjusted = False
    ask = partial(
        judge_motion, text=text, backend=backend, robot=robot, render=render, frames=frames, recorder=recorder
    )
    for k in range(max_rounds + 1):
        if k == 0 and first is not None:
            judged = first
        else:
            judged = ask(dress(current.motion), f"round{k}", k)
            if on_step:
                on_step()
        record: dict[str, Any] = {"round": k, "judge": judged.verdict.model_dump(mode="json")}
        rounds.append(record)
        success = judged.verdict.success
        if success or k == max_rounds:
            break
        curves = _adjustment(judged, record, text, backend, primitives, recorder, k + 1)
        if on_step:
            on_step()
        if curves is None:
            break
        for side, curve in curves.items():
            offsets[side] = offsets[side] + curve
        current = adjust_wrists(start, offsets, robot=robot)
        adjusted = True
        after = observe(dress(current.motion), robot, frames)
        record["displacement_cm"] = _displacement_cm(judged.observation, after)
        log.info("round %d: moved wrists by %s cm", k + 1, record["displacement_cm"])
    return LoopResult(result=current, rounds=rounds, success=success, adjusted=adjusted)


def _adjustment(
    judged: Judged,
    record: dict[str, Any],
    text: str,
    backend: ModelBackend,
    primitives: Primitives,
    recorder: Recorder | None,
    round_index: int,
) -> dict[str, np.ndarray] | None:
    """The adjust agent's wrist offset curves (T, 3) [m] per side; None when they move no wrist."""
    obs = judged.observation
    entries = adjust(backend, text, judged.verdict.suggestion, obs, judged.images, round_index, primitives, recorder)
    record["commands"] = [e.model_dump(mode="json") for e in entries]
    at_frames = sampled_offsets(entries, obs, primitives)
    record["commanded_cm"] = {s: np.round(100 * np.linalg.norm(v, axis=1), 1).tolist() for s, v in at_frames.items()}
    curves = offset_curves(at_frames, obs)
    if not any(np.any(np.abs(c) > 1e-9) for c in curves.values()):
        record["note"] = "the commands move no wrist inside its motion; stopping"
        return None
    return curves
