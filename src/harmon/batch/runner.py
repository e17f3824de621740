"""A batch: plan (what is new, changed or failed), run (serially, on local processes or on Ray),
record every input in the index as it finishes."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from harmon.batch.executor import run_tasks
from harmon.batch.index import Index, Record
from harmon.batch.inputs import content_hash, expand_inputs, output_name
from harmon.batch.tasks import BatchOptions, Task, retarget_one

BatchProgress = Callable[[int, int, Record], None]  # (inputs finished, inputs to run, the latest record)


@dataclass(frozen=True)
class BatchResult:
    out: Path
    records: tuple[Record, ...]  # every input of the batch, in input order
    ran: tuple[Record, ...]  # the inputs retargeted by this run, in the order they finished
    skipped: int  # inputs already done with the same content and options
    seconds: float  # [s] wall time of the run

    @property
    def failed(self) -> tuple[Record, ...]:
        return tuple(r for r in self.records if r.status == "failed")

    @property
    def frames(self) -> int:
        """Frames of every input done (this run's and the unchanged ones)."""
        return sum(r.frames or 0 for r in self.records)

    @property
    def frames_run(self) -> int:
        """Frames retargeted by this run."""
        return sum(r.frames or 0 for r in self.ran if r.status == "done")

    @property
    def passing(self) -> int:
        """Inputs done whose motion passes every quality check."""
        return sum(r.passes_checks is True for r in self.records)

    def failing_checks(self) -> list[tuple[str, int]]:
        """(check, inputs failing it), the most failed first (then by name)."""
        counts: dict[str, int] = {}
        for record in self.records:
            for name in record.failed_checks or ():
                counts[name] = counts.get(name, 0) + 1
        return sorted(counts.items(), key=lambda item: (-item[1], item[0]))

    @property
    def worker_frames_per_second(self) -> float:
        """Frames retargeted by this run over the seconds its workers spent on them (0 if none)."""
        seconds = sum(r.seconds for r in self.ran if r.status == "done")
        return sum(r.frames or 0 for r in self.ran) / seconds if seconds > 0 else 0.0


def _names(root: Path, files: list[Path]) -> list[str]:
    """Output names; inputs that would share one keep their suffix ("clip_bvh", "clip_npy")."""
    names = [output_name(root, f) for f in files]
    clash = {n for n in names if names.count(n) > 1}
    return [f"{n}_{f.suffix.lstrip('.')}" if n in clash else n for n, f in zip(names, files, strict=True)]


def plan(spec: str | Path, out: Path, options: BatchOptions) -> tuple[list[Task], list[Record], list[str]]:
    """Tasks to run, records of inputs kept as they are, and every input (absolute path) in order."""
    root, files = expand_inputs(spec)
    known = Index(out).load()
    todo, kept, order = [], [], []
    for path, name in zip(files, _names(root, files), strict=True):
        key = str(path.resolve())
        order.append(key)
        sha = content_hash(path)
        old = known.get(key)
        folder = (Path(out) / name).resolve()
        if (
            old is not None
            and old.status == "done"
            and old.sha256 == sha
            and old.options == options.digest()
            and (folder / "motion.npz").is_file()
        ):
            kept.append(old)
            continue
        todo.append(Task(key, str(folder), name, sha, options))
    return todo, kept, order


def run_batch(
    spec: str | Path,
    out: Path,
    options: BatchOptions | None = None,
    *,
    jobs: int = 1,
    ray_address: str | None = None,
    progress: BatchProgress | None = None,
) -> BatchResult:
    """Retarget every input of ``spec`` (a folder or a glob) into ``out/<name>/`` and index them."""
    options = options or BatchOptions()
    out = Path(out)
    start = time.perf_counter()
    todo, kept, order = plan(spec, out, options)  # no inputs, or no cluster: nothing is written
    records = run_tasks(retarget_one, todo, jobs=jobs, ray_address=ray_address)  # joins Ray before writing
    out.mkdir(parents=True, exist_ok=True)
    index = Index(out)
    latest = {r.input: r for r in kept}
    ran: list[Record] = []
    for done, record in enumerate(records, start=1):
        index.append(record)
        latest[record.input] = record
        ran.append(record)
        if progress is not None:
            progress(done, len(todo), record)
    others = [r for k, r in index.load().items() if k not in latest]  # inputs of earlier batches
    ordered = [latest[k] for k in order if k in latest]
    index.rewrite([*ordered, *others])
    return BatchResult(out, tuple(ordered), tuple(ran), len(kept), time.perf_counter() - start)


__all__ = ["BatchProgress", "BatchResult", "plan", "run_batch"]
