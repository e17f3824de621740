"""Which folders a run may write, and the temporary folders that runs leave beside them.

A command's ``--out`` is replaced whole (or, for in-place writers such as ``harmon render``, gets
some of its files replaced). :func:`check_out_dir` refuses, before any work, what that would
destroy by surprise: a plain file, the current folder or one of its parents, a folder holding the
input, and a non-empty folder that is not an earlier Harmon output (unless ``force``).

Temporary folders are named ``.NAME.*`` beside ``NAME`` and hold an owner file (process id and
start time). :func:`clean_stale` removes those whose process no longer runs, so a run killed
outright (``kill -9``, a power cut) is cleaned up by the next run into the same ``--out``.
"""

from __future__ import annotations

import glob
import json
import logging
import os
import shutil
from collections.abc import Iterable
from pathlib import Path

from harmon.errors import InputError
from harmon.io.config import CONFIG_FILE

log = logging.getLogger(__name__)

OWNER_FILE = ".harmon-owner"  # inside a temporary folder: "pid start-time"
# files by which an output of an earlier Harmon version is recognised
REPORT_FILES: tuple[str, ...] = ("report.json", "render.json", "results.json", "index.jsonl", "study.json")


def is_harmon_output(folder: Path) -> bool:
    """Whether ``folder`` was written by Harmon (its config.json, or a report of an older version)."""
    config = folder / CONFIG_FILE
    if config.is_file():
        try:
            return "harmon" in json.loads(config.read_text())
        except (OSError, ValueError, TypeError):
            return False
    return any((folder / name).is_file() for name in REPORT_FILES)


def _inside(path: Path, folder: Path) -> bool:
    return path == folder or folder in path.parents


def check_out_dir(
    out: Path | str, *, force: bool = False, inputs: Iterable[Path | str] = (), in_place: bool = False
) -> Path:
    """``out`` as an absolute path when a run may write it, else an ``InputError`` saying why.

    ``inputs``: files the run reads, which must not lie inside a folder that gets replaced.
    ``in_place``: only some files of an existing folder are replaced (the folder itself stays).
    """
    shown = f"--out {out}"
    path = Path(os.path.abspath(out))
    here = Path.cwd().resolve()
    resolved = path.resolve()
    if not in_place and resolved in (here, *here.parents):
        which = "the current folder" if resolved == here else "a parent of the current folder"
        raise InputError(shown, f"is {which}, which would be replaced whole; give a new folder (e.g. out/run1)")
    if path.exists() and not path.is_dir():
        if force and not in_place:
            return path
        raise InputError(
            shown, "is a file, not a folder; choose another --out" + ("" if in_place else " or pass --force")
        )
    for item in inputs:
        source = Path(os.path.abspath(item)).resolve()
        if not in_place and _inside(source, resolved):
            raise InputError(shown, f"holds the input {item}, which replacing the folder would delete")
    if path.is_dir() and not force and not is_harmon_output(path):
        entries = sorted(p.name for p in path.iterdir() if not p.name.startswith("."))
        if entries:
            what = "its files would be replaced" if in_place else "it would be replaced whole"
            raise InputError(
                shown,
                f"is a folder of {len(entries)} item(s) that is not a Harmon output (e.g. {entries[0]!r}); "
                f"{what}: pass --force, or choose another --out",
            )
    return path


def _start_time(pid: int) -> str | None:
    """The start time of process ``pid`` (clock ticks since boot), None when it does not run."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except FileNotFoundError:
        return None
    except OSError:  # no /proc: fall back on whether the id is taken
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return None
        except PermissionError:
            pass
        return "?"
    return stat.rsplit(")", 1)[1].split()[19]


def mark_owner(folder: Path) -> None:
    """Record in ``folder`` that this process is writing it."""
    pid = os.getpid()
    (folder / OWNER_FILE).write_text(f"{pid} {_start_time(pid) or '?'}\n")


def release(folder: Path) -> None:
    """Remove the owner record before ``folder`` becomes an output."""
    (folder / OWNER_FILE).unlink(missing_ok=True)


def is_abandoned(folder: Path) -> bool:
    """Whether the temporary ``folder`` belongs to no running process."""
    try:
        pid_text, started = (folder / OWNER_FILE).read_text().split()
        pid = int(pid_text)
    except FileNotFoundError:
        return True  # left between its creation and its owner record, or by an older version
    except (OSError, ValueError):
        return True
    now = _start_time(pid)
    return now is None or (started != "?" and now != "?" and now != started)


def temporary_names(out: Path) -> list[Path]:
    """Folders named like the temporary folders of ``out`` (``.NAME.*``)."""
    return sorted(p for p in out.parent.glob(f".{glob.escape(out.name)}.*") if p.is_dir() and not p.is_symlink())


def clean_stale(out: Path | str) -> list[Path]:
    """Remove the temporary folders of ``out`` left by runs that no longer exist; returns them."""
    out = Path(out)
    removed = []
    for folder in temporary_names(out):
        if folder.name.startswith(f".{out.name}.old-") and not out.exists():
            folder.rename(out)  # killed between moving the old output aside and the new one in
            log.warning("restored %s from an interrupted run", out)
            continue
        if is_abandoned(folder):
            shutil.rmtree(folder, ignore_errors=True)
            removed.append(folder)
    if removed:
        log.info("removed %d temporary folder(s) of earlier runs beside %s", len(removed), out)
    return removed
