"""``OUT/index.jsonl``: one JSON line per input of a batch, appended as each input finishes.

Fields: ``input`` (path as given), ``output`` (folder below OUT), ``status`` ("done" or "failed"),
``frames``, ``seconds``, ``metrics`` (the quality checks: metric -> value, and ``passed``), ``error``
(the reason of a failure), ``failed_checks`` (the quality checks the motion fails), ``sha256`` (of the input's content) and ``options`` (a digest of the
retargeting options). Lines are flushed one by one, so a batch killed half way keeps every input
it finished; a later line for the same input replaces an earlier one, and a finished batch
rewrites the file with one line per input.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

FILE_NAME = "index.jsonl"


@dataclass(frozen=True)
class Record:
    input: str
    output: str
    status: str  # "done" | "failed"
    sha256: str
    options: str
    frames: int | None = None
    seconds: float = 0.0
    metrics: dict[str, Any] | None = None
    error: str | None = None
    failed_checks: list[str] | None = None  # quality checks the motion fails (None: not measured)

    @property
    def passes_checks(self) -> bool | None:
        """Whether a done input passes every quality check (None: failed, or not measured)."""
        if self.status != "done" or not self.metrics or "passed" not in self.metrics:
            return None
        return bool(self.metrics["passed"])

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def batch_folder(path: Path | str) -> Path | None:
    """The batch output ``path`` names (a folder holding ``index.jsonl``, or that file), else None."""
    path = Path(path)
    if path.name == FILE_NAME and path.is_file():
        return path.parent
    if path.is_dir() and (path / FILE_NAME).is_file():
        return path
    return None


class Index:
    """The index file of an output folder."""

    def __init__(self, out: Path) -> None:
        self.path = Path(out) / FILE_NAME

    def load(self) -> dict[str, Record]:
        """input -> its latest record; unreadable lines (a line cut by a kill) are ignored."""
        records: dict[str, Record] = {}
        if not self.path.is_file():
            return records
        for line in self.path.read_text().splitlines():
            try:
                raw = json.loads(line)
                record = Record(**raw)
            except (json.JSONDecodeError, TypeError):
                continue
            records[record.input] = record
        return records

    def append(self, record: Record) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with open(self.path, "a") as fh:
            fh.write(json.dumps(record.as_dict(), sort_keys=True) + "\n")
            fh.flush()
            os.fsync(fh.fileno())

    def rewrite(self, records: list[Record]) -> None:
        """Replace the file by one line per record (through a temporary file)."""
        tmp = self.path.with_suffix(".jsonl.tmp")
        tmp.write_text("".join(json.dumps(r.as_dict(), sort_keys=True) + "\n" for r in records))
        os.replace(tmp, self.path)


__all__ = ["FILE_NAME", "Index", "Record", "batch_folder"]
