"""``edit_motion``: the VLM editing stage the pipeline calls (paper Sec. 3.2).

1. ``split`` divides the description into head, hand and body parts.
2. At the same time: ``head`` gives head keyframes (from the words, the length and the fps),
   ``fingers`` gives finger poses per interval (from the grid of the starting motion's sampled
   frames), ``classify`` decides whether wrist editing can help the body part.
3. If it can, the judge/adjust loop edits the arms (``loop.py``).
4. Q* = body (edited or as retargeted) + fingers + head.

Files under ``out_dir``: ``agents/*.json`` (every exchange, without images or key) and, when
frames are rendered, ``edit/roundK/frames.png`` and ``edit/roundK/frames/frame_XX.png`` (what the
agents were shown). Frames are rendered when a ``renderer`` is passed, and always for a real
model (which needs pictures); the offline agents read keypoints instead.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from harmon.agents.ask import Recorder
from harmon.agents.backend import Image, LlmOptions, backend_kind, make_backend
from harmon.agents.commands import PRIMITIVE_MODES
from harmon.agents.cued import CuedBackend
from harmon.agents.observation import sample_frames
from harmon.agents.roles import classify, fingers, head, split
from harmon.agents.schemas import NOTHING, ClassifyAnswer, FingerInterval, HeadKeyframe, SplitAnswer
from harmon.cues import MotionCues
from harmon.edit.capabilities import can_move_fingers, can_move_head, finger_report, hands_phrase, head_report
from harmon.edit.compose import compose, t_pose_start
from harmon.edit.fingers import FingerTrajectory, finger_trajectory
from harmon.edit.head import HeadTrajectory, head_trajectory
from harmon.edit.loop import MAX_ROUNDS, adjust_loop
from harmon.edit.modes import get_mode
from harmon.errors import InputError, UnknownNameError
from harmon.retarget import RetargetResult
from harmon.robots import RobotModel, load_robot
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

AGENTS_DIR = "agents"
FRAMES_DIR = "edit"


@dataclass(frozen=True)
class EditResult:
    motion: RobotMotion  # Q*: body + fingers + head
    body: RobotMotion  # Q_b: the body the loop ended with (or the starting body)
    report: dict[str, Any]  # JSON-ready, for report.json's "edit" section
    split: SplitAnswer | None = None
    head_keyframes: tuple[HeadKeyframe, ...] = ()
    finger_intervals: tuple[FingerInterval, ...] = ()
    classify: ClassifyAnswer | None = None
    rounds: tuple[dict[str, Any], ...] = ()
    retarget: RetargetResult | None = field(default=None, repr=False)  # the final body's IK result


def _is_nothing(text: str) -> bool:
    return text.strip().lower().rstrip(".") in (NOTHING, "nothing", "none", "")


class _Frames:
    """Renders the sampled frames of a motion into ``out_dir/edit/NAME`` (or nothing without a renderer)."""

    def __init__(self, out_dir: Path, renderer: Any, frames: int) -> None:
        self.out_dir = out_dir
        self.renderer = renderer
        self.frames = frames

    def __call__(self, motion: RobotMotion, name: str) -> tuple[list[Image], Image | None]:
        if self.renderer is None:
            return [], None
        from harmon.render.outputs import render_motion

        folder = self.out_dir / FRAMES_DIR / name
        result = render_motion(
            motion,
            folder,
            frames=self.frames,
            size=self.renderer.size,
            video=False,
            renderer=self.renderer,
            sampling="equal",  # the agents see equal intervals, as in the paper
        )
        rel = lambda p: str(Path(p).relative_to(self.out_dir))  # noqa: E731
        images = [Image(png=Path(p).read_bytes(), label=rel(p)) for p in result.frames]
        return images, Image(png=Path(result.grid).read_bytes(), label=rel(result.grid))


def edit_motion(
    motion: RobotMotion,
    *,
    text: str,
    out_dir: Path | str,
    fps: float | None = None,
    llm: str = "offline",
    base_url: str | None = None,
    mode: str = "harmon",
    primitives: str = "fixed",
    retarget: RetargetResult | None = None,
    renderer: Any = None,
    frames: int = 4,
    size: int = 480,
    llm_timeout: float = 120.0,
    max_rounds: int = MAX_ROUNDS,
    robot: RobotModel | None = None,
    progress: Callable[[int, int], None] | None = None,
    cues: MotionCues | None = None,
) -> EditResult:
    """Add head and finger motion to ``motion`` and adjust its arms to match ``text``.

    ``retarget`` (the IK result that produced ``motion``) is needed to re-solve the arms; without
    it the arms are left as they are. ``renderer`` a ``harmon.render.scene.MotionRenderer`` to
    reuse; one is made (and closed) when a real model needs pictures and none is given.
    ``progress(done, total)`` is called after each agent step (total: the most steps there can be).
    ``cues``: the head and hand cues the generator read from ``text`` (the offline agents use them).
    """
    started = time.perf_counter()
    spec = get_mode(mode)
    if primitives not in PRIMITIVE_MODES:
        raise UnknownNameError("primitives", primitives, PRIMITIVE_MODES)
    if not text or not text.strip():
        raise InputError("text", "the motion description is empty")
    if frames < 2:
        raise InputError("frames", f"need at least 2 sampled frames, got {frames}")
    robot = robot or load_robot(motion.robot)
    fps = float(fps or motion.fps)
    out_dir = Path(out_dir)
    kind, _ = backend_kind(llm)
    backend = make_backend(LlmOptions(llm=llm, base_url=base_url, timeout=llm_timeout))
    label = getattr(backend, "label", kind)
    if cues is not None:
        backend = CuedBackend(backend, cues)
    recorder = Recorder(out_dir / AGENTS_DIR, backend=label)
    own_renderer = None
    if renderer is None and kind == "openai":
        from harmon.render.scene import MotionRenderer

        renderer = own_renderer = MotionRenderer(robot, size=size)
    try:
        steps = _Steps(progress, 2 + 2 * max_rounds + 1)
        result = _edit(
            motion,
            text,
            out_dir,
            fps,
            backend,
            recorder,
            spec,
            primitives,
            retarget,
            renderer,
            frames,
            max_rounds,
            robot,
            label,
            started,
            steps,
        )
        steps.finish()
        return result
    finally:
        if own_renderer is not None:
            own_renderer.close()


class _Steps:
    def __init__(self, progress: Callable[[int, int], None] | None, total: int) -> None:
        self.progress, self.total, self.done = progress, total, 0

    def step(self) -> None:
        self.done = min(self.done + 1, self.total)
        if self.progress is not None:
            self.progress(self.done, self.total)

    def finish(self) -> None:
        if self.progress is not None and self.done < self.total:
            self.done = self.total
            self.progress(self.total, self.total)


def _edit(
    motion,
    text,
    out_dir,
    fps,
    backend,
    recorder,
    spec,
    primitives,
    retarget,
    renderer,
    frames,
    max_rounds,
    robot,
    label,
    started,
    steps,
) -> EditResult:
    render = _Frames(out_dir, renderer, frames)
    start = retarget
    if spec.t_pose_start:
        if retarget is None:
            raise InputError("vlm-only mode", "needs the retargeting result (its legs and IK targets)")
        start = t_pose_start(retarget, robot)
    elif retarget is not None and retarget.motion is not motion:
        if retarget.motion.num_frames != motion.num_frames:
            raise InputError("retarget", f"has {retarget.motion.num_frames} frames, the motion {motion.num_frames}")
        start = replace(retarget, motion=motion)  # edit the motion given; re-solve from its IK targets
    body0 = start.motion if start is not None else motion
    sampled = sample_frames(body0.num_frames, frames)
    seconds: dict[str, float] = {}

    stamp = time.perf_counter()
    parts = split(backend, text, recorder)
    seconds["split"] = time.perf_counter() - stamp
    steps.step()
    asked_head = spec.head_and_fingers and not _is_nothing(parts.head_motion)
    asked_fingers = spec.head_and_fingers and not _is_nothing(parts.hand_motion)
    want_head = asked_head and can_move_head(robot)  # else reported "not possible on this robot"
    want_fingers = asked_fingers and can_move_fingers(robot)
    want_adjust = spec.adjust and not _is_nothing(parts.body_motion)
    stamp = time.perf_counter()
    _, grid = render(body0, "start") if want_fingers else ([], None)
    with ThreadPoolExecutor(max_workers=3) as pool:
        head_job = pool.submit(head, backend, parts.head_motion, body0.num_frames, fps, recorder) if want_head else None
        finger_job = (
            pool.submit(
                fingers,
                backend,
                parts.hand_motion,
                body0.num_frames,
                len(sampled),
                grid,
                recorder,
                sampled.tolist(),
                hands_phrase(robot),
            )
            if want_fingers
            else None
        )
        classify_job = pool.submit(classify, backend, parts.body_motion, recorder) if want_adjust else None
        keyframes = head_job.result() if head_job else []
        intervals = finger_job.result() if finger_job else []
        verdict = classify_job.result() if classify_job else None
    seconds["head_fingers_classify"] = time.perf_counter() - stamp
    steps.step()

    head_traj: HeadTrajectory | None = head_trajectory(keyframes, body0.num_frames, fps, robot) if keyframes else None
    finger_traj: FingerTrajectory | None = (
        finger_trajectory(intervals, sampled, body0.num_frames, fps, robot) if intervals else None
    )
    zero = not spec.head_and_fingers

    def dress(body: RobotMotion) -> RobotMotion:
        return compose(body, robot, head_traj, finger_traj, zero_head_and_fingers=zero)

    report: dict[str, Any] = {
        "mode": spec.name,
        "llm": label,
        "primitives": primitives,
        "frames": sampled.tolist(),
        "split": parts.model_dump(),
        "head": head_report(robot, parts.head_motion, keyframes) if keyframes or asked_head else None,
        "fingers": finger_report(robot, parts.hand_motion, intervals) if intervals or asked_fingers else None,
        "classify": verdict.model_dump() if verdict else None,
    }
    body, final_result, rounds, success, adjusted = body0, start, [], None, False
    if verdict is not None and verdict.judge:
        if start is None:
            report["adjust_skipped"] = "no retargeting result to re-solve the arms with"
        else:
            stamp = time.perf_counter()
            loop = adjust_loop(
                start,
                text=parts.body_motion,
                backend=backend,
                robot=robot,
                dress=dress,
                render=render,
                frames=frames,
                primitives=primitives,
                recorder=recorder,
                max_rounds=max_rounds,
                on_step=steps.step,
            )
            seconds["adjust_loop"] = time.perf_counter() - stamp
            rounds, success, adjusted = loop.rounds, loop.success, loop.adjusted
            if adjusted:
                body, final_result = loop.result.motion, loop.result
    elif spec.adjust and verdict is not None:
        report["adjust_skipped"] = "classify: wrist editing cannot help this description"
    report.update({"rounds": rounds, "success": success, "adjusted": adjusted})
    final = dress(body)
    seconds["total"] = time.perf_counter() - started
    report["seconds"] = {k: round(v, 3) for k, v in seconds.items()}
    return EditResult(
        motion=final,
        body=body,
        report=report,
        split=parts,
        head_keyframes=tuple(keyframes),
        finger_intervals=tuple(intervals),
        classify=verdict,
        rounds=tuple(rounds),
        retarget=final_result,
    )
