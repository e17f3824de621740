"""One input of a batch, retargeted into its own folder: the unit of work of every executor.

``retarget_one`` is a plain top-level function of picklable values, so local processes and Ray
workers run exactly the same code as a serial batch. The options carry the robot's reference (a
built-in name or a spec file); each process loads that robot once
(``harmon.batch.executor.worker_robot``) and hands it to every input.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from harmon.batch.executor import worker_robot
from harmon.batch.index import Record
from harmon.configs import check_fields, option
from harmon.motion.importers.config import ImportConfig


@dataclass(frozen=True)
class BatchConfig:
    """How a batch runs: local processes, or tasks on a Ray cluster."""

    jobs: int = option(1, help="Batch: local worker processes.", low=1)
    ray: str | None = option(
        None, help="Batch: run on Ray; a head address (HOST:6379), auto (this machine's cluster) or local."
    )

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class BatchOptions:
    """The single-file ``harmon retarget`` options, applied to every input (paths absolute: workers
    may run elsewhere)."""

    robot: str = "gr1t1"  # the robot's reference (RobotModel.reference): a built-in name or a spec's absolute path
    source: ImportConfig = field(default_factory=ImportConfig)

    def digest(self) -> str:
        """A short digest: an input retargeted with other options is done again."""
        s = self.source
        keys = {"robot": self.robot, "format": s.format, "sample": s.sample, "fps": s.fps}
        keys.update(
            smpl_model=str(s.smpl_model) if s.smpl_model else None, bvh_map=str(s.bvh_map) if s.bvh_map else None
        )
        return hashlib.sha256(json.dumps(keys, sort_keys=True).encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Task:
    input: str  # absolute path
    out: str  # absolute path of the input's output folder
    output: str  # the folder's name below the batch output
    sha256: str
    options: BatchOptions


def _quality(report: dict) -> dict[str, Any]:
    """The record's ``metrics`` (every checked metric and ``passed``) and ``failed_checks``."""
    quality = report.get("retarget", {}).get("quality")
    if not quality:
        return {}
    metrics = {**{c["metric"]: c["value"] for c in quality["checks"]}, "passed": quality["passed"]}
    return {"metrics": metrics, "failed_checks": [c["metric"] for c in quality["checks"] if c["passed"] is False]}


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
        s = o.source
        used = OPTIONS[s.format if s.format != "auto" else detect_format(task.input)[0]]  # each input its own
        result = retarget_file(
            Path(task.input),
            Path(task.out),
            robot=worker_robot(o.robot),
            format=s.format,
            sample=s.sample if "sample" in used else None,
            smpl_model=s.smpl_model if "smpl_model" in used else None,
            bvh_map=s.bvh_map if "bvh_map" in used else None,
            fps=s.fps,
        )
    except HarmonError as exc:
        return record("failed", error=str(exc))
    except Exception as exc:  # a bug or a broken file the importers did not foresee: this input only
        return record("failed", error=f"{type(exc).__name__}: {exc}")
    return record("done", frames=result.motion.num_frames, **_quality(result.report))


__all__ = ["BatchConfig", "BatchOptions", "Task", "retarget_one"]
