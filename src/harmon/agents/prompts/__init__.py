"""The agents' system prompts, one text file per role, filled with ``string.Template``."""

from __future__ import annotations

from functools import cache
from pathlib import Path
from string import Template

PROMPT_DIR = Path(__file__).parent


@cache
def _template(role: str) -> Template:
    return Template((PROMPT_DIR / f"{role}.txt").read_text())


def prompt(role: str, **values: object) -> str:
    """The system prompt of ``role`` with its ``$placeholders`` filled."""
    return _template(role).substitute({k: str(v) for k, v in values.items()})
