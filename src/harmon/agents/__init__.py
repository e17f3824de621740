"""LLM/VLM agents of the editing loop: backends, the six roles, offline rules.

``make_backend(LlmOptions(llm=...))`` picks a backend (offline, replay:DIR, or a model behind an
OpenAI-compatible endpoint); ``harmon.agents.roles`` asks each role and validates its answer.
"""

from harmon.agents.ask import Recorder, ask
from harmon.agents.backend import BACKENDS, AgentRequest, Image, LlmOptions, Message, ModelBackend, make_backend
from harmon.agents.errors import AgentAnswerError, LlmRequestError
from harmon.agents.observation import Observation, observe, sample_frames

__all__ = [
    "BACKENDS",
    "AgentAnswerError",
    "AgentRequest",
    "Image",
    "LlmOptions",
    "LlmRequestError",
    "Message",
    "ModelBackend",
    "Observation",
    "Recorder",
    "ask",
    "make_backend",
    "observe",
    "sample_frames",
]
