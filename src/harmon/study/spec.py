"""The files of a study: ``study.json`` (items, their clips and hidden modes) and the answer schema.

The paper's human study scores each video on three aspects, one point each when the rater marks
it as matching the description: finger and head movements, arm movements, overall body
coordination; its appendix asks which results fit the description best (several may be chosen
when they fit equally well). Both are asked here for every item.
"""

from __future__ import annotations

import json
from pathlib import Path, PurePosixPath

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from harmon.errors import InputError

SCHEMA = "harmon.study/1"
STUDY_FILE = "study.json"
ANSWERS_FILE = "answers.jsonl"
ASPECTS: tuple[tuple[str, str], ...] = (
    ("head_fingers", "finger and head movements"),
    ("arms", "arm movements"),
    ("body", "overall body coordination"),
)
ASPECT_KEYS = tuple(k for k, _ in ASPECTS)
MAX_RATER = 64  # characters of a rater name


def _relative(value: str) -> str:
    """A path inside the study folder: relative, with no ``..`` and no backslash."""
    path = PurePosixPath(value)
    if not value or path.is_absolute() or ".." in path.parts or "\\" in value or "\x00" in value:
        raise ValueError(f"must be a path inside the study folder, got {value!r}")
    return value


class Clip(BaseModel):
    """One video of an item; ``mode`` is never sent to the rater's browser."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    clip: str = Field(pattern=r"^[0-9a-f]{12}$")  # opaque token, also the video's URL name
    mode: str
    video: str = Field(pattern=r"\.mp4$")  # path relative to the study folder
    run: str  # the generate output folder, relative to the study folder

    _inside = field_validator("video", "run")(_relative)


class Item(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    id: str
    text: str
    clips: tuple[Clip, ...]


class Study(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    study_schema: str = Field(SCHEMA, alias="schema")
    prompts: str
    modes: tuple[str, ...]
    robot: str
    seed: int
    items: tuple[Item, ...]

    def item(self, item_id: str) -> Item | None:
        return next((i for i in self.items if i.id == item_id), None)


class AspectScores(BaseModel):
    """One clip's marks: True where the rater found the aspect matching the description."""

    model_config = ConfigDict(frozen=True, extra="forbid", strict=True)

    head_fingers: bool
    arms: bool
    body: bool


class Join(BaseModel):
    """A rater claiming a name (the body of ``POST /api/raters``)."""

    model_config = ConfigDict(frozen=True, extra="forbid", strict=True)

    rater: str = Field(min_length=1, max_length=MAX_RATER)

    _printable = field_validator("rater")(lambda value: _printable_name(value))


def _printable_name(value: str) -> str:
    value = value.strip()
    if not value or not value.isprintable():
        raise ValueError("the rater name must be printable text")
    return value


class Answer(BaseModel):
    """One rater's answer to one item (the body of ``POST /api/answers``)."""

    model_config = ConfigDict(frozen=True, extra="forbid", strict=True)

    rater: str = Field(min_length=1, max_length=MAX_RATER)
    item: str = Field(min_length=1, max_length=200)
    scores: dict[str, AspectScores]  # clip token -> marks, one entry per clip of the item
    best: list[str] = Field(min_length=1)  # the clips that fit the description best

    _printable = field_validator("rater")(lambda value: _printable_name(value))

    def check_against(self, item: Item) -> None:
        """ValueError unless the answer covers exactly the item's clips."""
        clips = {c.clip for c in item.clips}
        if set(self.scores) != clips:
            raise ValueError(f"scores must give every clip of item {item.id} exactly once")
        if len(set(self.best)) != len(self.best) or not set(self.best) <= clips:
            raise ValueError("best must list distinct clips of the item")


def load_study(folder: Path | str) -> Study:
    folder = Path(folder)
    path = folder / STUDY_FILE
    if not path.is_file():
        raise InputError(str(folder), f"has no {STUDY_FILE} (make one with harmon study make)")
    try:
        return Study.model_validate(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError, ValidationError) as exc:
        raise InputError(str(path), f"not a Harmon study file ({str(exc).splitlines()[0]})") from None
