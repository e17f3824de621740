"""One input of a batch, retargeted into its own folder: the unit of work of every executor.

``retarget_one`` is a plain top-level function of picklable values, so local processes and Ray
workers run exactly the same code as a serial batch.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from harmon.batch.index import Record


@dataclass(frozen=True)
class BatchOptions:
    """The single-file ``harmon retarget`` options, applied to every input."""

    robot: str = "gr1t1"
    format: str = "auto"
    sample: int | None = None  # MDM inputs only (default 0)
    smpl_model: str | None = None
    bvh_map: str | None = None
    fps: float | None = None

    def digest(self) -> str:
        """A short digest: an input retargeted with other options is done again."""
        return hashlib.sha256(json.dumps(asdict(self), sort_keys=True).encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Task:
    input: str  # absolute path
    out: str  # absolute path of the input's output folder
    output: str  # the folder's name below the batch output
    sha256: str
    options: BatchOptions


def _metrics(report: dict) -> dict | None:
    quality = report.get("quality")
    if not quality:
        return None
    return {**{c["metric"]: c["value"] for c in quality["checks"]}, "passed": quality["passed"]}


def retarget_one(task: Task) -> Record:
    """Retarget one input; any error becomes a failed record with its reason (the batch goes on)."""
    from harmon.errors import HarmonError
    from harmon.motion.importers import OPTIONS, detect_format
    from harmon.pipeline import retarget_file

    start = time.perf_counter()
    o = task.options

    def record(status: str, **fields: Any) -> Record:
        return Record(
            input=task.input,
            output=task.output,
            status=status,
            sha256=task.sha256,
            options=o.digest(),
            seconds=time.perf_counter() - start,
            **fields,
        )

    try:
        used = OPTIONS[o.format if o.format != "auto" else detect_format(task.input)[0]]  # each input its own
        result = retarget_file(
            Path(task.input),
            Path(task.out),
            robot=o.robot,
            format=o.format,
            sample=o.sample if "sample" in used else None,
            smpl_model=Path(o.smpl_model) if o.smpl_model and "smpl_model" in used else None,
            bvh_map=Path(o.bvh_map) if o.bvh_map and "bvh_map" in used else None,
            fps=o.fps,
        )
    except HarmonError as exc:
        return record("failed", error=str(exc))
    except Exception as exc:  # a bug or a broken file the importers did not foresee: this input only
        return record("failed", error=f"{type(exc).__name__}: {exc}")
    return record("done", frames=result.motion.num_frames, metrics=_metrics(result.report))


__all__ = ["BatchOptions", "Task", "retarget_one"]
