"""The editing stage's requests, asked together wherever they are independent.

The critical path of one judge/adjust round is four round trips to the model, two rounds six:

1. ``split`` and ``classify`` (classify reads the whole description), while the starting motion's
   frames are rendered;
2. ``head``, ``fingers`` and the first ``judge`` (it needs only the arms, so it judges the
   starting body as it is, without waiting for the head and fingers);
3. ``adjust``, then the arms are solved again and rendered; 4. ``judge``; (5. ``adjust``; 6. ``judge``).
"""

from __future__ import annotations

import contextlib
import shutil
from collections.abc import Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from harmon.agents.ask import Recorder
from harmon.agents.backend import Image, ModelBackend
from harmon.agents.commands import Primitives
from harmon.agents.observation import sample_frames
from harmon.agents.roles import classify, fingers, head, split
from harmon.agents.schemas import NOTHING, ClassifyAnswer, FingerInterval, HeadKeyframe, SplitAnswer
from harmon.edit.capabilities import can_move_fingers, can_move_head, hands_phrase
from harmon.edit.loop import Judged, judge_motion
from harmon.edit.modes import Mode
from harmon.interrupts import interrupted
from harmon.robots import RobotModel
from harmon.types import RobotMotion

T = TypeVar("T")
FRAMES_DIR = "edit"
START = "start"  # edit/start/: the starting motion's frames, shown to fingers and the first judge


def is_nothing(text: str) -> bool:
    return text.strip().lower().rstrip(".") in (NOTHING, "nothing", "none", "")


class Frames:
    """Renders the sampled frames of a motion into ``out_dir/edit/NAME`` (or nothing without a renderer).

    ``make`` builds the renderer at the first frames asked for (while the first requests are on
    their way) and :meth:`close` closes it; a ``renderer`` given is used as it is.
    """

    def __init__(self, out_dir: Path, renderer: Any, frames: int, make: Callable[[], Any] | None = None) -> None:
        self.out_dir = out_dir
        self.renderer = renderer
        self.frames = frames
        self._make = make if renderer is None else None
        self._own: Any = None

    def close(self) -> None:
        if self._own is not None:
            self._own.close()
            self._own = self.renderer = None

    def __call__(self, motion: RobotMotion, name: str) -> tuple[list[Image], Image | None]:
        if self.renderer is None and self._make is not None:
            self.renderer = self._own = self._make()
            self._make = None
        if self.renderer is None:
            return [], None
        from harmon.render.outputs import render_motion

        folder = self.out_dir / FRAMES_DIR / name
        result = render_motion(
            motion,
            folder,
            robot=self.renderer.robot,
            frames=self.frames,
            size=self.renderer.size,
            video=False,
            renderer=self.renderer,
            sampling="equal",  # the agents see equal intervals, as in the paper
        )
        images = [Image(png=Path(p).read_bytes(), label=self._label(p)) for p in result.frames]
        return images, Image(png=Path(result.grid).read_bytes(), label=self._label(result.grid))

    def _label(self, path: Path) -> str:
        return str(Path(path).relative_to(self.out_dir))

    def discard(self, name: str) -> None:
        shutil.rmtree(self.out_dir / FRAMES_DIR / name, ignore_errors=True)


@dataclass(frozen=True)
class Session:
    """What every request of one editing run needs."""

    robot: RobotModel
    backend: ModelBackend
    recorder: Recorder
    mode: Mode
    primitives: Primitives
    fps: float  # [Hz]
    frames: int  # sampled frames shown to the agents
    max_rounds: int
    render: Frames


@dataclass(frozen=True)
class FirstWave:
    parts: SplitAnswer
    verdict: ClassifyAnswer | None  # None when the mode does not adjust the arms
    images: list[Image]  # the starting motion's sampled frames
    grid: Image | None  # the same frames in one picture


@dataclass(frozen=True)
class SecondWave:
    keyframes: list[HeadKeyframe]
    intervals: list[FingerInterval]
    judged: Judged | None  # round 0 of the judge/adjust loop, when it runs
    asked_head: bool = False  # the description has head motion (asked unless the robot cannot move its head)
    asked_fingers: bool = False


def _maybe(pool: ThreadPoolExecutor, wanted: bool, fn: Callable[..., T], *args: Any) -> Future[T] | None:
    return pool.submit(fn, *args) if wanted else None


@contextlib.contextmanager
def _together(workers: int) -> Iterator[ThreadPoolExecutor]:
    """Threads for requests asked at once. After an error the others are awaited (their recordings
    land before the output is cleaned up); after Ctrl-C they are not (a request may take minutes)."""
    pool = ThreadPoolExecutor(max_workers=workers)
    try:
        yield pool
    except Exception as exc:
        pool.shutdown(wait=not interrupted(exc), cancel_futures=True)
        raise
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown(wait=True)


def first_wave(session: Session, text: str, body: RobotMotion) -> FirstWave:
    """``split`` and ``classify`` at once, while the starting frames are rendered."""
    with _together(2) as pool:
        parts_job = pool.submit(split, session.backend, text, session.recorder)
        verdict_job = _maybe(pool, session.mode.adjust, classify, session.backend, text, session.recorder)
        images, grid = session.render(body, START)  # here: the renderer belongs to this thread
        return FirstWave(parts_job.result(), verdict_job.result() if verdict_job else None, images, grid)


def second_wave(session: Session, first: FirstWave, body: RobotMotion, can_adjust: bool) -> SecondWave:
    """``head``, ``fingers`` and the first ``judge`` at once (the judge sees the starting arms)."""
    s, parts, count = session, first.parts, body.num_frames
    asked_head = s.mode.head_and_fingers and not is_nothing(parts.head_motion)
    asked_fingers = s.mode.head_and_fingers and not is_nothing(parts.hand_motion)
    want_head = asked_head and can_move_head(s.robot)  # else reported "not possible on this robot"
    want_fingers = asked_fingers and can_move_fingers(s.robot)
    want_judge = can_adjust and first.verdict is not None and first.verdict.judge and not is_nothing(parts.body_motion)
    if not (want_fingers or want_judge):
        s.render.discard(START)
    sampled = sample_frames(count, s.frames).tolist()
    with _together(3) as pool:
        head_job = _maybe(pool, want_head, head, s.backend, parts.head_motion, count, s.fps, s.recorder)
        hands = hands_phrase(s.robot)
        finger_args = (s.backend, parts.hand_motion, count, len(sampled), first.grid, s.recorder, sampled, hands)
        finger_job = _maybe(pool, want_fingers, fingers, *finger_args)
        judge_kw = dict(text=parts.body_motion, backend=s.backend, robot=s.robot, frames=s.frames, recorder=s.recorder)
        judge_job = _maybe(pool, want_judge, _first_judge, body, first.images, judge_kw)
        return SecondWave(
            head_job.result() if head_job else [],
            finger_job.result() if finger_job else [],
            judge_job.result() if judge_job else None,
            asked_head,
            asked_fingers,
        )


def _first_judge(body: RobotMotion, images: list[Image], options: dict[str, Any]) -> Judged:
    """Round 0 on the frames already rendered for the fingers agent."""
    return judge_motion(body, START, 0, render=lambda motion, name: (images, None), **options)
