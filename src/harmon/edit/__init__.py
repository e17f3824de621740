"""Editing: head and finger trajectories, wrist primitives, the judge/adjust loop, the modes."""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.lazy import lazy_exports

if TYPE_CHECKING:
    from harmon.edit.api import EditResult, edit_motion
    from harmon.edit.modes import MODES, Mode, get_mode

_EXPORTS = {
    "EditResult": "harmon.edit.api",
    "edit_motion": "harmon.edit.api",
    "MODES": "harmon.edit.modes",
    "Mode": "harmon.edit.modes",
    "get_mode": "harmon.edit.modes",
}
__getattr__ = lazy_exports(__name__, _EXPORTS)

__all__ = ["MODES", "EditResult", "Mode", "edit_motion", "get_mode"]
