"""adjust: wrist commands at each sampled frame that carry out the judge's suggestion."""

from __future__ import annotations

import logging

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import AgentRequest, Image, Message, ModelBackend
from harmon.agents.commands import MAX_DISTANCE, Primitives, command_list
from harmon.agents.observation import Observation
from harmon.agents.prompts import prompt
from harmon.agents.roles.judge import frame_parts
from harmon.agents.schemas import AdjustAnswer, AdjustEntry, Movement

log = logging.getLogger(__name__)


def _system(count: int, primitives: Primitives) -> str:
    if primitives == "flexible":
        note = (
            'Write the distance in metres after a colon, e.g. "move_up:0.12"; '
            f"each distance lies between 0 and {MAX_DISTANCE:g}."
        )
        examples = {
            "example_left": "move_up:0.1",
            "example_chain": "move_up:0.15;move_left:0.1",
            "example_head": "move_toward_head:0.12",
        }
    else:
        note = "Each command moves the wrist by the fixed distance given above."
        examples = {"example_left": "move_up", "example_chain": "move_up;move_left", "example_head": "move_toward_head"}
    return prompt(
        "adjust",
        num_sampled=count,
        last=count - 1,
        commands=command_list(primitives),
        distance_note=note,
        **examples,
    )


def adjust(
    backend: ModelBackend,
    text: str,
    suggestion: str,
    observation: Observation,
    images: list[Image],
    round_index: int,
    primitives: Primitives = "fixed",
    recorder: Recorder | None = None,
) -> list[AdjustEntry]:
    """One entry per sampled frame, in order; a frame the answer left out gets ``no_change``."""
    count = observation.count
    user = (f"Human motion: {text}\nSuggestion: {suggestion}", *frame_parts(images, observation.sampled.tolist()))
    request = AgentRequest(
        role="adjust",
        name=f"adjust_round{round_index}",
        messages=(Message("system", (_system(count, primitives),)), Message("user", user)),
        context={"text": text, "suggestion": suggestion, "observation": observation, "primitives": primitives},
    )
    context = {"num_sampled": count, "primitives": primitives}
    answer = ask(backend, request, AdjustAnswer, recorder, context=context)
    by_frame = {e.frame: e for e in answer.root}
    out = []
    for i in range(count):
        if i not in by_frame:
            log.info("adjust answer has no frame %d; no change there", i)
        out.append(by_frame.get(i) or AdjustEntry(frame=i, reasoning="not given", movement=Movement()))
    return out
