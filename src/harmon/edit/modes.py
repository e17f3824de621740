"""The editing modes: Harmon and the paper's three baselines.

- ``harmon``: head and fingers from the agents, arms adjusted by the judge/adjust loop.
- ``retarget-only``: the retargeted body as it is, with Harmon's head and fingers added.
- ``vlm-only``: no human-motion prior for the upper body: editing starts from a static T pose
  (waist, arms and head at the T pose), legs and pelvis from the retargeted motion.
- ``no-head-finger``: Harmon with head and finger joints left at zero.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import get_args

from harmon.choices import EditMode
from harmon.errors import UnknownNameError

EDIT_MODES: tuple[str, ...] = get_args(EditMode)


@dataclass(frozen=True)
class Mode:
    name: str
    adjust: bool  # run classify / judge / adjust on the arms
    head_and_fingers: bool  # ask the head and fingers agents
    t_pose_start: bool  # upper body starts from the static T pose


MODES: dict[str, Mode] = {
    "harmon": Mode("harmon", adjust=True, head_and_fingers=True, t_pose_start=False),
    "retarget-only": Mode("retarget-only", adjust=False, head_and_fingers=True, t_pose_start=False),
    "vlm-only": Mode("vlm-only", adjust=True, head_and_fingers=True, t_pose_start=True),
    "no-head-finger": Mode("no-head-finger", adjust=True, head_and_fingers=False, t_pose_start=False),
}


def get_mode(name: str) -> Mode:
    if name not in MODES:
        raise UnknownNameError("editing mode", name, [*MODES, "none"])
    return MODES[name]
