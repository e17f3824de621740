"""``config.json``: the resolved options of the run that wrote a folder, beside its outputs.

It names the command and Harmon's version (which also marks the folder as a Harmon output, see
:mod:`harmon.io.outdir`), and every option with the value the run used, defaults included, so a
run can be repeated or compared.
"""

from __future__ import annotations

import dataclasses
import enum
import json
from pathlib import Path
from typing import Any

from harmon import __version__

CONFIG_FILE = "config.json"


def plain(value: Any) -> Any:
    """JSON-ready: dataclasses and mappings as objects, paths as text, enums by value."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    if isinstance(value, enum.Enum):
        return plain(value.value)
    if isinstance(value, Path):
        return str(value)
    if value is None or isinstance(value, bool | int | float | str):
        return value
    return str(value)


def write_config(folder: Path, command: str, options: dict[str, Any]) -> Path:
    """Write ``folder/config.json`` for ``command`` run with ``options``."""
    path = Path(folder) / CONFIG_FILE
    body = {"harmon": {"version": __version__, "command": command}, **plain(options)}
    path.write_text(json.dumps(body, indent=2, ensure_ascii=False) + "\n")
    return path
