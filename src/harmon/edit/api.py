"""``edit_motion``: the VLM editing stage the pipeline calls (paper Sec. 3.2).

1. ``split`` divides the description into head, hand and body parts while ``classify`` decides
   whether wrist editing can help (it reads the whole description).
2. At the same time: ``head`` gives head keyframes (from the words, the length and the fps),
   ``fingers`` gives finger poses per interval (from the grid of the starting motion's sampled
   frames), and the first ``judge`` looks at the starting arms.
3. If classify said yes, the judge/adjust loop edits the arms (``loop.py``).
4. Q* = body (edited or as retargeted) + fingers + head.

See :mod:`harmon.edit.waves` for why this order. Files under ``out_dir``: ``agents/*.json``
(every exchange, without images or key) and, when frames are rendered, ``edit/NAME/frames.png``
and ``edit/NAME/frames/frame_XX.png`` (what the agents were shown: ``start``, ``round1``, ...).
Frames are rendered when a ``renderer`` is passed, and always for a backend that needs
pictures (a real model); the offline agents read keypoints instead.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import partial
from pathlib import Path
from typing import Any, cast

from harmon.agents.ask import Recorder
from harmon.agents.backend import LlmOptions, make_backend
from harmon.agents.commands import PRIMITIVE_MODES, Primitives
from harmon.agents.cued import CuedBackend
from harmon.agents.observation import sample_frames
from harmon.agents.schemas import ClassifyAnswer, FingerInterval, HeadKeyframe, SplitAnswer
from harmon.cues import MotionCues
from harmon.edit.capabilities import finger_report, head_report
from harmon.edit.compose import compose, t_pose_start
from harmon.edit.fingers import finger_trajectory
from harmon.edit.head import HeadTrajectory, head_trajectory
from harmon.edit.loop import MAX_ROUNDS, Dress, LoopResult, adjust_loop
from harmon.edit.modes import get_mode
from harmon.edit.waves import FirstWave, Frames, SecondWave, Session, first_wave, is_nothing, second_wave
from harmon.errors import HarmonError, InputError, UnknownNameError
from harmon.retarget import RetargetResult
from harmon.robots import RobotModel
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

AGENTS_DIR = "agents"
# the head of a generated motion whose generator read no head motion in the text: level throughout
LEVEL = (
    HeadKeyframe(keyframe=0, reasoning="no head motion asked: level", head_pitch=0.0, head_yaw=0.0, head_roll=0.0),
)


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
    notes: tuple[str, ...] = ()  # one line each: a fallback taken (e.g. a replay made for other requests)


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
    robot: RobotModel,
    progress: Callable[[int, int], None] | None = None,
    cues: MotionCues | None = None,
) -> EditResult:
    """Add head and finger motion to ``motion`` of ``robot`` and adjust its arms to match ``text``.

    ``retarget`` (the IK result that produced ``motion``) is needed to re-solve the arms; without
    it the arms are left as they are. ``renderer`` a ``harmon.render.scene.MotionRenderer`` to
    reuse; one is made (and closed) when the backend needs pictures and none is given.
    ``progress(done, total)`` is called after each agent step (total: the most steps there can be).
    ``cues``: the head and hand cues the generator read from ``text`` (the offline agents use them);
    with cues and no head keyframes, the head is held level (the generator read no head motion).
    """
    started = time.perf_counter()
    _check(text, primitives, frames)
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    backend = make_backend(LlmOptions(llm=llm, base_url=base_url, timeout=llm_timeout))
    if cues is not None:
        backend = CuedBackend(backend, cues)
    make = partial(_renderer, robot, size) if backend.needs_images else None
    render = Frames(Path(out_dir), renderer, frames, make=make)
    try:
        session = Session(
            robot=robot,
            backend=backend,
            recorder=Recorder(Path(out_dir) / AGENTS_DIR, backend=backend.label),
            mode=get_mode(mode),
            primitives=cast(Primitives, primitives),  # checked by _check
            fps=float(fps or motion.fps),
            frames=frames,
            max_rounds=max_rounds,
            render=render,
            level_head=cues is not None,
        )
        return _edit(session, motion, text, retarget, _Steps(progress, 2 + 2 * max_rounds), started)
    finally:
        render.close()


def _renderer(robot: RobotModel, size: int) -> Any:
    from harmon.render.scene import MotionRenderer

    return MotionRenderer(robot, size=size)


def _check(text: str, primitives: str, frames: int) -> None:
    if primitives not in PRIMITIVE_MODES:
        raise UnknownNameError("primitives", primitives, PRIMITIVE_MODES)
    if not text or not text.strip():
        raise InputError("text", "the motion description is empty")
    if frames < 2:
        raise InputError("frames", f"need at least 2 sampled frames, got {frames}")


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


def _starting_point(
    session: Session, motion: RobotMotion, retarget: RetargetResult | None
) -> tuple[RetargetResult | None, RobotMotion]:
    """The IK result the arms are re-solved from (if any) and the body the agents start from."""
    if session.mode.t_pose_start:
        if retarget is None:
            raise InputError("vlm-only mode", "needs the retargeting result (its legs and IK targets)")
        start = t_pose_start(retarget, session.robot)
        return start, start.motion
    if retarget is None:
        return None, motion
    if retarget.motion is not motion:
        if retarget.motion.num_frames != motion.num_frames:
            raise InputError("retarget", f"has {retarget.motion.num_frames} frames, the motion {motion.num_frames}")
        retarget = replace(retarget, motion=motion)  # edit the motion given; re-solve from its IK targets
    return retarget, motion


def _dresser(session: Session, second: SecondWave, body: RobotMotion) -> Dress:
    """body -> body with the head and fingers (Q_b -> Q*)."""
    n, robot, mode = body.num_frames, session.robot, session.mode
    sampled = sample_frames(n, session.frames)
    head = head_trajectory(second.keyframes, n, session.fps, robot) if second.keyframes else None
    if not second.keyframes and session.level_head:
        head = _level(n, session.fps, robot)
    fingers = finger_trajectory(second.intervals, sampled, n, session.fps, robot) if second.intervals else None
    return lambda motion: compose(motion, robot, head, fingers, zero_head_and_fingers=not mode.head_and_fingers)


def _level(num_frames: int, fps: float, robot: RobotModel) -> HeadTrajectory | None:
    """The head held level throughout; None (the body's own head kept) on a robot whose head joints
    the mapping cannot read (it says why in the log; head cues would fail there with that reason)."""
    try:
        return head_trajectory(list(LEVEL), num_frames, fps, robot)
    except HarmonError as exc:
        log.warning("head not held level: %s", exc)
        return None


def _edit(
    session: Session,
    motion: RobotMotion,
    text: str,
    retarget: RetargetResult | None,
    steps: _Steps,
    started: float,
) -> EditResult:
    start, body0 = _starting_point(session, motion, retarget)
    seconds: dict[str, float] = {}
    stamp = time.perf_counter()
    first = first_wave(session, text, body0)
    seconds["split_classify"], stamp = time.perf_counter() - stamp, time.perf_counter()
    steps.step()
    second = second_wave(session, first, body0, can_adjust=start is not None)
    seconds["head_fingers_judge"], stamp = time.perf_counter() - stamp, time.perf_counter()
    steps.step()
    dress = _dresser(session, second, body0)
    loop = None
    if second.judged is not None and start is not None:
        loop = adjust_loop(
            start,
            text=first.parts.body_motion,
            backend=session.backend,
            robot=session.robot,
            dress=dress,
            render=session.render,
            frames=session.frames,
            primitives=session.primitives,
            recorder=session.recorder,
            max_rounds=session.max_rounds,
            on_step=steps.step,
            first=second.judged,
        )
        seconds["adjust_loop"] = time.perf_counter() - stamp
    steps.finish()
    final = loop.result if loop is not None and loop.adjusted else start
    return _result(session, body0, first, second, loop, dress, final, seconds, started)


def _result(
    session: Session,
    body0: RobotMotion,
    first: FirstWave,
    second: SecondWave,
    loop: LoopResult | None,
    dress: Dress,
    final: RetargetResult | None,
    seconds: dict[str, float],
    started: float,
) -> EditResult:
    adjusted = loop is not None and loop.adjusted
    body = loop.result.motion if loop is not None and adjusted else body0
    report = _report(session, body0, first, second, loop)
    if final is not None and second.intervals and session.mode.adjust:  # curled fingers kept off the body
        from harmon.retarget.curled_hands import clear_curled_hands

        stamp = time.perf_counter()
        cleared = clear_curled_hands(final, body, dress(body), robot=session.robot)
        seconds["curled_hands"] = time.perf_counter() - stamp
        report["curled_hands"] = {"frames_met": cleared.met, "frames_solved": cleared.frames}
        if cleared.frames:
            body = cleared.body
            final = replace(final, motion=body)
    seconds["total"] = time.perf_counter() - started
    report["seconds"] = {k: round(v, 3) for k, v in seconds.items()}
    notes = tuple(getattr(session.backend, "notes", ()))
    report["notes"] = list(notes)
    return EditResult(
        motion=dress(body),
        body=body,
        report=report,
        split=first.parts,
        head_keyframes=tuple(second.keyframes),
        finger_intervals=tuple(second.intervals),
        classify=first.verdict,
        rounds=tuple(loop.rounds if loop else ()),
        retarget=final,
        notes=notes,
    )


def _report(
    session: Session, body0: RobotMotion, first: FirstWave, second: SecondWave, loop: LoopResult | None
) -> dict[str, Any]:
    verdict, robot, parts = first.verdict, session.robot, first.parts
    report: dict[str, Any] = {
        "mode": session.mode.name,
        "llm": session.backend.label,
        "primitives": session.primitives,
        "frames": sample_frames(body0.num_frames, session.frames).tolist(),
        "split": parts.model_dump(),
        "head": head_report(robot, parts.head_motion, second.keyframes)
        if second.keyframes or second.asked_head
        else None,
        "fingers": (
            finger_report(robot, parts.hand_motion, second.intervals)
            if second.intervals or second.asked_fingers
            else None
        ),
        "classify": verdict.model_dump() if verdict else None,
    }
    if verdict is not None and not verdict.judge:
        report["adjust_skipped"] = "classify: wrist editing cannot help this description"
    elif verdict is not None and is_nothing(first.parts.body_motion):
        report["adjust_skipped"] = "split: the description has no body motion to adjust"
    elif verdict is not None and second.judged is None:
        report["adjust_skipped"] = "no retargeting result to re-solve the arms with"
    report["rounds"] = list(loop.rounds) if loop else []
    report["success"] = loop.success if loop else None
    report["adjusted"] = bool(loop and loop.adjusted)
    return report
