"""Answers stored as they come: one JSON line each, flushed and synced before the reply.

A crash loses nothing that was acknowledged; a line cut short by a crash while it was written is
skipped when the answers are read. A rater may answer an item again: the last answer counts.
"""

from __future__ import annotations

import json
import logging
import os
import threading
import time
from pathlib import Path
from typing import Any

from harmon.study.spec import Answer

log = logging.getLogger(__name__)


class AnswerStore:
    """The append-only answers file of a study."""

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path)
        self._lock = threading.Lock()

    def append(self, answer: Answer) -> dict[str, Any]:
        record = {**answer.model_dump(mode="json"), "time": round(time.time(), 3)}
        line = json.dumps(record, ensure_ascii=False, sort_keys=True) + "\n"
        with self._lock:
            with open(self.path, "a", encoding="utf-8") as f:
                f.write(line)
                f.flush()
                os.fsync(f.fileno())
        return record

    def read(self) -> list[dict[str, Any]]:
        """Every stored answer in order; unreadable lines are skipped with a warning."""
        if not self.path.is_file():
            return []
        out = []
        with self._lock:
            text = self.path.read_text(encoding="utf-8", errors="replace")
        for number, line in enumerate(text.splitlines(), start=1):
            if not line.strip():
                continue
            try:
                record = json.loads(line)
                Answer.model_validate({k: record[k] for k in ("rater", "item", "scores", "best")})
            except (ValueError, KeyError, TypeError) as exc:
                log.warning("%s:%d: skipped an unreadable answer (%s)", self.path, number, exc)
                continue
            out.append(record)
        return out

    def latest(self) -> dict[tuple[str, str], dict[str, Any]]:
        """(rater, item) -> the last answer of that rater to that item."""
        return {(r["rater"], r["item"]): r for r in self.read()}
