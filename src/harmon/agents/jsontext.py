"""Finding the JSON in a model's reply: a fenced block, or the first bare object or list."""

from __future__ import annotations

import json
import re
from typing import Any

_FENCE = re.compile(r"```[ \t]*([A-Za-z0-9_+-]*)[ \t]*\n?(.*?)```", re.DOTALL)
_TRAILING_COMMA = re.compile(r",\s*([}\]])")


class NoJsonError(ValueError):
    """The reply holds no parsable JSON value."""


def _loads(text: str) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return json.loads(_TRAILING_COMMA.sub(r"\1", text))  # a common slip, harmless to repair


def _balanced(text: str, start: int) -> str | None:
    """The bracketed span starting at ``text[start]`` ('{' or '['), respecting strings."""
    closing = {"{": "}", "[": "]"}
    stack = [closing[text[start]]]
    in_string = escaped = False
    for i in range(start + 1, len(text)):
        ch = text[i]
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in closing:
            stack.append(closing[ch])
        elif ch in "}]":
            if not stack or ch != stack.pop():
                return None
            if not stack:
                return text[start : i + 1]
    return None


def extract_json(reply: str) -> Any:
    """The JSON value in ``reply``; raises ``NoJsonError`` when there is none.

    Tried in order: every fenced code block (```json ... ``` first), the whole reply, then each
    bare ``{...}`` or ``[...]`` span from the left.
    """
    if not isinstance(reply, str) or not reply.strip():
        raise NoJsonError("the reply is empty")
    blocks = sorted(_FENCE.findall(reply), key=lambda b: b[0].lower() != "json")
    candidates = [body for _, body in blocks] + [reply]
    errors: list[str] = []
    for candidate in candidates:
        try:
            return _loads(candidate.strip())
        except json.JSONDecodeError as exc:
            errors.append(str(exc))
    for i, ch in enumerate(reply):
        if ch in "{[":
            span = _balanced(reply, i)
            if span is None:
                continue
            try:
                return _loads(span)
            except json.JSONDecodeError as exc:
                errors.append(str(exc))
    raise NoJsonError(f"no valid JSON found ({errors[0] if errors else 'no braces'})")
