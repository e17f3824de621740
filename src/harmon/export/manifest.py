"""``manifest.json``: what an export folder holds and the conventions of its files.

Layout (format ``harmon.export/1``)::

    {
      "format": "harmon.export/1",
      "trainer_format": "mjlab",            # the --format written (an alias is resolved)
      "robot": "gr1t1",
      "source": "motion" | "sim",           # the kinematic or the simulated motion
      "dataset": true | false,              # from a batch's index.jsonl
      "fps": 50.0,                          # [Hz] rate of every clip
      "layout": {...},                      # joint and body order, quaternion order, frames
      "clips": [{"name", "files", "frames", "fps", "duration_s", "source"}, ...],
      "files": [...],                       # files shared by the clips (a sidecar, a packed layout)
      "failed": [{"name", "motion", "error"}, ...],
      "skipped": [{"input", "reason"}, ...] # batch inputs without a motion to export
    }
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from harmon.export.base import ClipFiles, Exporter
from harmon.export.clip_task import ClipOutcome
from harmon.robots.model import RobotModel

FORMAT = "harmon.export/1"
FILE_NAME = "manifest.json"


def manifest(
    exporter: Exporter,
    robot: RobotModel,
    *,
    source: str,
    dataset: bool,
    clips: list[ClipFiles],
    extras: tuple[str, ...] = (),
    failed: tuple[ClipOutcome, ...] = (),
    skipped: tuple[tuple[str, str], ...] = (),
) -> dict[str, Any]:
    rates = sorted({c.fps for c in clips})
    return {
        "format": FORMAT,
        "trainer_format": exporter.name,
        "robot": robot.spec.name,
        "source": source,
        "dataset": dataset,
        "fps": rates[0] if len(rates) == 1 else rates,
        "layout": exporter.layout(robot),
        "clips": [c.as_dict() for c in clips],
        "files": list(extras),
        "failed": [{"name": f.name, "motion": f.motion, "error": f.error} for f in failed],
        "skipped": [{"input": i, "reason": r} for i, r in skipped],
    }


def write_manifest(folder: Path, content: dict[str, Any]) -> Path:
    path = Path(folder) / FILE_NAME
    path.write_text(json.dumps(content, indent=1) + "\n")
    return path


def read_manifest(folder: Path) -> dict[str, Any]:
    return json.loads((Path(folder) / FILE_NAME).read_text())


__all__ = ["FILE_NAME", "FORMAT", "manifest", "read_manifest", "write_manifest"]
