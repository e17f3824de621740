"""fingers: one finger pose per interval between sampled frames, from the grid and the description."""

from __future__ import annotations

import logging

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import AgentRequest, Image, Message, ModelBackend
from harmon.agents.prompts import prompt
from harmon.agents.schemas import FingerInterval, FingersAnswer

log = logging.getLogger(__name__)


def fingers(
    backend: ModelBackend,
    hand_text: str,
    num_frames: int,
    num_sampled: int,
    grid: Image | None,
    recorder: Recorder | None = None,
    sampled: list[int] | None = None,
    hands: str = "two five-fingered hands",
) -> list[FingerInterval]:
    """Exactly ``num_sampled - 1`` intervals, in order; a missing one repeats its nearest neighbour.

    ``hands`` describes the robot's hands in the prompt (``edit.capabilities.hands_phrase``)."""
    intervals = max(num_sampled - 1, 1)
    system = prompt(
        "fingers",
        hands=hands,
        num_sampled=num_sampled,
        second_last=intervals - 1,
        last=intervals,
        num_intervals=intervals,
    )
    shown = ", ".join(str(f) for f in sampled) if sampled is not None else ""
    tiles = f" (motion frames {shown}, in reading order)" if shown else ""
    user: tuple[str | Image, ...] = (f"Human motion: {hand_text}\nMotion length: {num_frames} frames\nFrames{tiles}:",)
    if grid is not None:
        user = (*user, grid)
    request = AgentRequest(
        role="fingers",
        name="fingers",
        messages=(Message("system", (system,)), Message("user", user)),
        context={"text": hand_text, "num_frames": num_frames, "num_sampled": num_sampled},
    )
    answer = ask(backend, request, FingersAnswer, recorder, context={"num_sampled": num_sampled})
    return cover_intervals(answer.root, intervals)


def cover_intervals(entries: list[FingerInterval], count: int) -> list[FingerInterval]:
    by_start: dict[int, FingerInterval] = {}
    for e in entries:
        by_start[e.frame[0]] = e
    out = []
    for i in range(count):
        if i in by_start:
            out.append(by_start[i])
            continue
        nearest = min(by_start, key=lambda s: (abs(s - i), s))
        log.info("finger interval [%d, %d] missing; using [%d, %d]", i, i + 1, nearest, nearest + 1)
        out.append(by_start[nearest].model_copy(update={"frame": (i, i + 1)}))
    return out
