"""Output folders that appear whole or not at all.

The outputs are written into a temporary folder beside ``out`` (``.NAME.XXXX.tmp``, marked with
this process's id), which replaces ``out`` only when everything succeeded. On any exception,
Ctrl-C included, the temporary folder is removed and an existing ``out`` is left as it was; the
swap itself is not interrupted by Ctrl-C. Temporary folders of killed runs are removed by the
next run into the same ``out``.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path

from harmon.errors import InputError
from harmon.io.outdir import check_out_dir, clean_stale, mark_owner, release

_discarded: list[Path] = []  # temporary folders removed because their run stopped before the end


def discard(tmp: Path) -> None:
    """Remove the temporary folder of a run that stopped early (and remember that one was)."""
    shutil.rmtree(tmp, ignore_errors=True)
    _discarded.append(tmp)


def discarded() -> int:
    """How many unfinished outputs this process has removed so far."""
    return len(_discarded)


def _made_parents(out: Path) -> list[Path]:
    """Create the folder holding ``out`` and its missing parents; the ones created, deepest first."""
    folder = out.parent
    missing = []
    for p in (folder, *folder.parents):
        if p.exists():
            break
        missing.append(p)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"--out {out}", f"cannot create {folder} ({exc.strerror or exc})") from None
    return missing


def _remove_made(made: list[Path]) -> None:
    for p in made:
        with contextlib.suppress(OSError):
            p.rmdir()  # only if still empty


def temporary_dir(out: Path, tag: str = "") -> Path:
    """A new temporary folder beside ``out``, with normal permissions and this process as owner."""
    prefix = f".{out.name}.{tag + '.' if tag else ''}"
    try:
        tmp = Path(tempfile.mkdtemp(prefix=prefix, suffix=".tmp", dir=out.parent))
    except OSError as exc:
        raise InputError(f"--out {out}", f"cannot write in {out.parent} ({exc.strerror or exc})") from None
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)  # a normal folder once in place, not mkdtemp's private 0700
    mark_owner(tmp)
    return tmp


@contextlib.contextmanager
def uninterrupted() -> Iterator[None]:
    """Defer Ctrl-C (SIGINT) and SIGTERM until the block is done (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    signals = {signal.SIGINT, signal.SIGTERM}
    old = signal.pthread_sigmask(signal.SIG_BLOCK, signals)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def replace_dir(tmp: Path, out: Path) -> None:
    """Move the finished ``tmp`` to ``out``, replacing what was there."""
    with uninterrupted():
        release(tmp)
        old = None
        if out.exists() or out.is_symlink():
            old = out.parent / f".{out.name}.old-{tmp.name}"
            out.rename(old)
        tmp.rename(out)
        if old is not None:
            if old.is_dir() and not old.is_symlink():
                shutil.rmtree(old, ignore_errors=True)
            else:
                old.unlink()


@contextlib.contextmanager
def atomic_output_dir(out: Path | str, *, force: bool = False) -> Iterator[Path]:
    """Yield a temporary folder beside ``out``; on success it replaces ``out``.

    ``out`` is checked first (:func:`harmon.io.outdir.check_out_dir`): a plain file, the current
    folder and a non-empty folder that is not a Harmon output are refused unless ``force``.
    """
    out = check_out_dir(out, force=force)
    made = _made_parents(out)
    try:
        clean_stale(out)
        tmp = temporary_dir(out)
    except BaseException:
        _remove_made(made)
        raise
    try:
        yield tmp
    except BaseException:
        discard(tmp)
        _remove_made(made)
        raise
    replace_dir(tmp, out)
