"""Prompt files: JSON lines ``{"id", "text", "preds"}`` (format of ``shared/eval/dev_prompts.jsonl``)."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harmon.errors import InputError
from harmon.evaluate.parse import parse_predicates
from harmon.evaluate.predicates import Predicate

ID_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,99}$")  # also the prompt's folder name


@dataclass(frozen=True)
class EvalPrompt:
    id: str
    text: str
    preds: tuple[Predicate, ...]
    raw_preds: tuple[dict[str, Any], ...]  # the JSON form, echoed in results.json
    line: int  # 1-based line in the prompts file


def load_prompts(path: Path | str, keypoints: tuple[str, ...], *, with_preds: bool = True) -> list[EvalPrompt]:
    """Every prompt of a JSON-lines file; blank lines are skipped.

    Errors name the file and line: invalid JSON, a missing or duplicate id, a missing text,
    a malformed predicate (with the prompt id and field). ``with_preds`` False: only ``id`` and
    ``text`` are read (a human study has no use for the predicates), ``preds`` may be absent.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(str(path), "no such prompts file")
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(str(path), f"cannot read prompts file ({exc})") from None
    prompts: list[EvalPrompt] = []
    seen: dict[str, int] = {}
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        where = f"{path}:{number}"
        try:
            raw = json.loads(line)
        except json.JSONDecodeError as exc:
            raise InputError(where, f"not valid JSON ({exc.msg} at column {exc.colno})") from None
        if not isinstance(raw, dict):
            raise InputError(where, "each line must be a JSON object with id, text and preds")
        pid = raw.get("id")
        if not isinstance(pid, str) or not ID_PATTERN.match(pid):
            raise InputError(where, f"missing or invalid 'id' {pid!r} (letters, digits, '_', '-', '.')")
        if pid in seen:
            raise InputError(where, f"duplicate id {pid!r} (first on line {seen[pid]})")
        text = raw.get("text")
        if not isinstance(text, str) or not text.strip():
            raise InputError(where, f"prompt {pid}: missing or empty 'text'")
        seen[pid] = number
        if not with_preds:
            prompts.append(EvalPrompt(pid, text.strip(), (), (), number))
            continue
        if "preds" not in raw:
            raise InputError(where, f"prompt {pid}: missing 'preds'")
        try:
            preds = parse_predicates(raw["preds"], pid, keypoints)
        except InputError as exc:
            raise InputError(where, str(exc)) from None
        prompts.append(EvalPrompt(pid, text.strip(), preds, tuple(raw["preds"]), number))
    if not prompts:
        raise InputError(str(path), "no prompts in the file")
    return prompts
