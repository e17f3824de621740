"""head: keyframes of head pitch, yaw and roll from the head-motion description."""

from __future__ import annotations

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import AgentRequest, Message, ModelBackend
from harmon.agents.prompts import prompt
from harmon.agents.schemas import HeadAnswer, HeadKeyframe


def head(
    backend: ModelBackend,
    head_text: str,
    num_frames: int,
    fps: float,
    recorder: Recorder | None = None,
) -> list[HeadKeyframe]:
    """Keyframes sorted by frame, clamped into the motion; frame 0 is all zeros."""
    user = f"Human motion: {head_text}\nMotion length: {num_frames} frames ({(num_frames - 1) / fps:.1f} s)"
    request = AgentRequest(
        role="head",
        name="head",
        messages=(Message("system", (prompt("head", fps=f"{fps:g}"),)), Message("user", (user,))),
        context={"text": head_text, "num_frames": num_frames, "fps": fps},
    )
    answer = ask(backend, request, HeadAnswer, recorder, context={"num_frames": num_frames})
    return normalise_keyframes(answer.root)


def normalise_keyframes(keyframes: list[HeadKeyframe]) -> list[HeadKeyframe]:
    """Sorted by frame; a later entry for the same frame wins; frame 0 forced to the neutral pose."""
    by_frame: dict[int, HeadKeyframe] = {}
    for k in keyframes:
        by_frame[k.keyframe] = k
    zero = HeadKeyframe(keyframe=0, reasoning="neutral start", head_pitch=0.0, head_yaw=0.0, head_roll=0.0)
    by_frame[0] = zero
    return [by_frame[f] for f in sorted(by_frame)]
