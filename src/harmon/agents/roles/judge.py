"""judge: does the robot in the sampled frames do what the description says?"""

from __future__ import annotations

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import AgentRequest, Image, Message, ModelBackend
from harmon.agents.observation import Observation
from harmon.agents.prompts import prompt
from harmon.agents.schemas import JudgeAnswer


def frame_parts(images: list[Image]) -> tuple[str | Image, ...]:
    parts: list[str | Image] = []
    for i, image in enumerate(images):
        parts += [f"Frame {i}:", image]
    return tuple(parts)


def judge(
    backend: ModelBackend,
    text: str,
    observation: Observation,
    images: list[Image],
    round_index: int,
    recorder: Recorder | None = None,
) -> JudgeAnswer:
    user = (f"Human motion description: {text}", *frame_parts(images))
    request = AgentRequest(
        role="judge",
        name=f"judge_round{round_index}",
        messages=(Message("system", (prompt("judge", num_sampled=observation.count),)), Message("user", user)),
        context={"text": text, "observation": observation},
    )
    return ask(backend, request, JudgeAnswer, recorder)
