"""The agents' answers as pydantic models, with exactly the paper's JSON keys.

Every number is clamped to its documented range instead of rejected (a model asked for at most
90 degrees that answers 95 meant "fully bent"); anything that cannot be read as the template asks
(missing key, wrong type, unknown command) is a validation error, which earns one re-ask.

Validation context (``model_validate(data, context=...)``):
``num_frames`` clamps head keyframes into the motion, ``num_sampled`` clamps finger intervals and
adjust frames to the sampled frames, ``primitives`` ("fixed" | "flexible") selects the command
language of the adjust agent.
"""

from __future__ import annotations

import logging
from typing import Annotated, Any, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    RootModel,
    ValidationInfo,
    field_validator,
)

from harmon.agents.commands import format_commands, parse_commands

log = logging.getLogger(__name__)

PITCH_RANGE = (-20.0, 20.0)  # [deg] negative looks up, positive looks down
YAW_RANGE = (-70.0, 70.0)  # [deg] positive looks left, negative right
ROLL_RANGE = (-20.0, 20.0)  # [deg] positive tilts right, negative left
BEND_RANGE = (0.0, 90.0)  # [deg] 0 straight, 90 fully bent
FINGERS: tuple[str, ...] = ("thumb", "index", "middle", "ring", "pinky")
SIDES: tuple[str, ...] = ("left", "right")


def _clamp(low: float, high: float, what: str):
    def check(value: float) -> float:
        if value < low or value > high:
            clamped = min(max(value, low), high)
            log.info("%s %g outside [%g, %g]; clamped to %g", what, value, low, high, clamped)
            return clamped
        return value

    return AfterValidator(check)


def _lower(value: Any) -> Any:
    return value.strip().lower() if isinstance(value, str) else value


class _Answer(BaseModel):
    model_config = ConfigDict(extra="ignore", frozen=True)


# ---- split ---------------------------------------------------------------------------------
NOTHING = "a person does nothing"


class SplitAnswer(_Answer):
    head_motion: str
    hand_motion: str
    body_motion: str

    @field_validator("head_motion", "hand_motion", "body_motion")
    @classmethod
    def _nonempty(cls, value: str) -> str:
        return value.strip() or NOTHING


# ---- head ----------------------------------------------------------------------------------
class HeadKeyframe(_Answer):
    keyframe: int
    reasoning: str = ""
    head_pitch: Annotated[float, _clamp(*PITCH_RANGE, "head_pitch")]  # [deg]
    head_yaw: Annotated[float, _clamp(*YAW_RANGE, "head_yaw")]  # [deg]
    head_roll: Annotated[float, _clamp(*ROLL_RANGE, "head_roll")]  # [deg]

    @field_validator("keyframe", mode="before")
    @classmethod
    def _frame(cls, value: Any, info: ValidationInfo) -> int:
        frame = int(round(float(value)))
        last = (info.context or {}).get("num_frames")
        high = (int(last) - 1) if last else frame
        if frame < 0 or frame > high:
            log.info("head keyframe %d outside the motion; clamped", frame)
        return min(max(frame, 0), max(high, 0))


class HeadAnswer(RootModel[list[HeadKeyframe]]):
    root: list[HeadKeyframe] = Field(min_length=1)


# ---- fingers -------------------------------------------------------------------------------
Bend = Annotated[float, _clamp(*BEND_RANGE, "finger bend")]  # [deg]
ThumbRot = Annotated[Literal["inward", "outward"], BeforeValidator(_lower)]


class FingerInterval(_Answer):
    frame: tuple[int, int]  # indices of two consecutive sampled frames
    reasoning: str = ""
    left_thumb_rot: ThumbRot
    left_thumb: Bend
    left_index: Bend
    left_middle: Bend
    left_ring: Bend
    left_pinky: Bend
    right_thumb_rot: ThumbRot
    right_thumb: Bend
    right_index: Bend
    right_middle: Bend
    right_ring: Bend
    right_pinky: Bend

    @field_validator("frame", mode="before")
    @classmethod
    def _interval(cls, value: Any, info: ValidationInfo) -> tuple[int, int]:
        if not isinstance(value, (list, tuple)) or len(value) != 2:
            raise ValueError("frame must be a pair [i, i+1] of sampled-frame indices")
        first = int(round(float(value[0])))
        n = (info.context or {}).get("num_sampled")
        if n:
            first = min(max(first, 0), max(int(n) - 2, 0))
        return first, first + 1

    def bend(self, side: str, finger: str) -> float:
        """[deg] bend of ``finger`` of ``side``."""
        return float(getattr(self, f"{side}_{finger}"))

    def thumb_rot(self, side: str) -> str:
        return str(getattr(self, f"{side}_thumb_rot"))


class FingersAnswer(RootModel[list[FingerInterval]]):
    root: list[FingerInterval] = Field(min_length=1)


# ---- classify ------------------------------------------------------------------------------
class ClassifyAnswer(_Answer):
    reasoning: str = ""
    judge: bool


# ---- judge ---------------------------------------------------------------------------------
class JudgeAnswer(_Answer):
    robot_motion: str = ""
    reasoning: str = ""
    success: bool
    suggestion: str = ""


# ---- adjust --------------------------------------------------------------------------------
class Movement(_Answer):
    left_wrist: str = "no_change"
    right_wrist: str = "no_change"

    @field_validator("left_wrist", "right_wrist", mode="before")
    @classmethod
    def _commands(cls, value: Any, info: ValidationInfo) -> str:
        primitives = (info.context or {}).get("primitives", "fixed")
        if isinstance(value, (list, tuple)):
            value = ";".join(str(v) for v in value)
        return format_commands(parse_commands("" if value is None else str(value), primitives), primitives)


class AdjustEntry(_Answer):
    frame: int  # index of a sampled frame
    reasoning: str = ""
    movement: Movement

    @field_validator("frame", mode="before")
    @classmethod
    def _frame(cls, value: Any, info: ValidationInfo) -> int:
        frame = int(round(float(value)))
        n = (info.context or {}).get("num_sampled")
        return min(max(frame, 0), int(n) - 1) if n else max(frame, 0)


class AdjustAnswer(RootModel[list[AdjustEntry]]):
    root: list[AdjustEntry] = Field(min_length=1)


SCHEMAS: dict[str, type[BaseModel]] = {
    "split": SplitAnswer,
    "head": HeadAnswer,
    "fingers": FingersAnswer,
    "classify": ClassifyAnswer,
    "judge": JudgeAnswer,
    "adjust": AdjustAnswer,
}
ROLES: tuple[str, ...] = tuple(SCHEMAS)
