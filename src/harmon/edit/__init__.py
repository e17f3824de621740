"""Editing: head and finger trajectories, wrist primitives, the judge/adjust loop, the modes."""

from harmon.edit.api import EditResult, edit_motion
from harmon.edit.modes import MODES, Mode, get_mode

__all__ = ["MODES", "EditResult", "Mode", "edit_motion", "get_mode"]
