"""Exports into the trainers people use: mjlab, BeyondMimic / Unitree CSV, holosoma, ProtoMotions,
SONIC, GMR and plain CSV (``docs/export.md`` has every convention).

One module per format; the shared parts are ``resample`` (interpolation and slerp),
``velocity`` (finite differences on the group), ``kinematics`` (body poses from MuJoCo's forward
kinematics, in MuJoCo's model order), ``trajectory`` (one clip as the formats read it),
``inputs`` (a motion or a batch's motions), ``manifest`` and ``api`` (the entry points). The names
below are imported when first used, so ``harmon --help`` loads no kinematics library.
"""

from __future__ import annotations

import importlib
from typing import Any

_LAZY = {
    "ExportConfig": "harmon.export.config",
    "ExportInputs": "harmon.export.inputs",
    "ExportResult": "harmon.export.api",
    "FORMATS": "harmon.export.formats",
    "export_inputs": "harmon.export.inputs",
    "export_motions": "harmon.export.api",
}


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module 'harmon.export' has no attribute {name!r}")
    return getattr(importlib.import_module(_LAZY[name]), name)


__all__ = sorted(_LAZY)
