"""judge: does the robot in the sampled frames do what the description says?"""

from __future__ import annotations

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import AgentRequest, Image, Message, ModelBackend
from harmon.agents.observation import Observation
from harmon.agents.prompts import prompt
from harmon.agents.schemas import JudgeAnswer


def frame_parts(images: list[Image], motion_frames: list[int] | None = None) -> tuple[str | Image, ...]:
    """ "Frame i (motion frame f):" then the picture, for every sampled frame."""
    parts: list[str | Image] = []
    for i, image in enumerate(images):
        at = f" (motion frame {motion_frames[i]})" if motion_frames is not None and i < len(motion_frames) else ""
        parts += [f"Frame {i}{at}:", image]
    return tuple(parts)


def judge(
    backend: ModelBackend,
    text: str,
    observation: Observation,
    images: list[Image],
    round_index: int,
    recorder: Recorder | None = None,
) -> JudgeAnswer:
    user = (f"Human motion description: {text}", *frame_parts(images, observation.sampled.tolist()))
    request = AgentRequest(
        role="judge",
        name=f"judge_round{round_index}",
        messages=(Message("system", (prompt("judge", num_sampled=observation.count),)), Message("user", user)),
        context={"text": text, "observation": observation},
    )
    return ask(backend, request, JudgeAnswer, recorder)
