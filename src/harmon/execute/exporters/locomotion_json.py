"""``execute/locomotion.json``: walking commands for the robot's own walking controller.

Layout (format ``harmon.locomotion/1``)::

    {
      "format": "harmon.locomotion/1",
      "rate_hz": 50.0,                      # commands are sent at this rate
      "frame": "...",                       # body frame: x along the pelvis heading, y left, z up
      "columns": ["t", "vx", "vy", "yaw_rate"],
      "units": {"t": "s", "vx": "m/s", "vy": "m/s", "yaw_rate": "rad/s"},
      "limits": {...},                      # the limits the commands respect
      "start_pose": [x, y, yaw],            # world pose the commands start from [m, m, rad]
      "segments": [{"mode": "stand" | "walk", "start": s, "end": s}, ...],
      "commands": [[t, vx, vy, yaw_rate], ...],   # row k is held from t_k to t_k+1
      "time_scaling": {...}                 # how much the motion was slowed to fit the limits
    }
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from harmon.errors import MotionFormatError
from harmon.execute.locomotion import LocomotionPlan, Segment
from harmon.execute.timeline import Timeline

FORMAT = "harmon.locomotion/1"
FRAME = (
    "body frame of the pelvis heading: x forward, y to the robot's left, z up; yaw_rate counter-clockwise "
    "seen from above; each row is held over one control period, integrated with the midpoint heading"
)


def write_locomotion(plan: LocomotionPlan, timeline: Timeline, path: Path) -> Path:
    times = np.arange(len(plan.commands)) / plan.rate
    rows = np.column_stack([times, plan.commands]).round(6).tolist()
    doc = {
        "format": FORMAT,
        "rate_hz": plan.rate,
        "frame": FRAME,
        "columns": ["t", "vx", "vy", "yaw_rate"],
        "units": {"t": "s", "vx": "m/s", "vy": "m/s", "yaw_rate": "rad/s"},
        "limits": plan.limits.as_dict(),
        "start_pose": [round(float(v), 6) for v in plan.start],
        "segments": [s.as_dict() for s in plan.segments],
        "commands": rows,
        "time_scaling": timeline.summary(),
    }
    path.write_text(json.dumps(doc, indent=1) + "\n")
    return path


def read_locomotion(path: Path) -> tuple[float, np.ndarray, np.ndarray, tuple[Segment, ...]]:
    """(rate [Hz], commands (N, 3), start pose (3,), segments) from a ``locomotion.json``."""
    try:
        doc = json.loads(Path(path).read_text())
        if doc.get("format") != FORMAT:
            raise MotionFormatError(str(path), f"not a {FORMAT} file")
        rows = np.asarray(doc["commands"], dtype=np.float64).reshape(-1, 4)
        segments = tuple(Segment(s["mode"], float(s["start"]), float(s["end"])) for s in doc["segments"])
        return float(doc["rate_hz"]), rows[:, 1:], np.asarray(doc["start_pose"], dtype=np.float64), segments
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise MotionFormatError(str(path), f"cannot read locomotion commands ({exc})") from None
