"""Ctrl-C, recognised even where an extension turned it into another error.

A SIGINT that lands inside compiled code (an extension being imported, a solver, a renderer) can
come out as an ``ImportError`` or a solver failure instead of ``KeyboardInterrupt``. While
:func:`watching` is active, every SIGINT is counted, so that :func:`interrupted` tells a Ctrl-C
from a real error whatever exception it became.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from types import FrameType

_count = 0  # SIGINTs received while watching


def _on_sigint(signum: int, frame: FrameType | None) -> None:
    global _count
    _count += 1
    raise KeyboardInterrupt()


@contextlib.contextmanager
def watching() -> Iterator[None]:
    """Count SIGINTs (each still raises ``KeyboardInterrupt``) in the main thread, if Python's own
    handler is in place; a host program's handler is left alone."""
    global _count
    _count = 0
    if threading.current_thread() is not threading.main_thread() or (
        signal.getsignal(signal.SIGINT) is not signal.default_int_handler
    ):
        yield
        return
    signal.signal(signal.SIGINT, _on_sigint)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, signal.default_int_handler)


def interrupted(exc: BaseException | None = None) -> bool:
    """Whether a Ctrl-C arrived while watching, or ``exc`` is, or comes from, a ``KeyboardInterrupt``."""
    if _count:
        return True
    seen: set[int] = set()
    current = exc
    while current is not None and id(current) not in seen:
        if isinstance(current, KeyboardInterrupt):
            return True
        seen.add(id(current))
        current = current.__cause__ or current.__context__
    return False
