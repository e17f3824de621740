"""The ``harmon`` command. Commands live in ``harmon.commands``; this file wires them and ends every run.

How a run ends (the same for every command):

- success: exit 0;
- bad input (any ``HarmonError``, a usage error, a file that cannot be written): one line
  ``harmon: error: ...`` on stderr, exit 2;
- a bug: one line ``harmon: internal error: ...``, exit 2;
- Ctrl-C: one line, exit 130 (SIGTERM: exit 143); the temporary output is removed (the line says
  so when there was one).

``--debug`` (anywhere on the command line) adds the traceback and the library's debug log.
Nothing heavy is imported before the handlers are in place, so an early Ctrl-C is handled too.
"""

from __future__ import annotations

import os
import signal
import sys
from typing import Any

from harmon.interrupts import interrupted, watching
from harmon.registry import Registry

# command name -> "module:attribute": a function (a command) or a typer.Typer (a group of commands)
COMMANDS: Registry[Any] = Registry(
    "command",
    {
        "generate": "harmon.commands.generate:run",
        "retarget": "harmon.commands.retarget:run",
        "render": "harmon.commands.render:run",
        "execute": "harmon.commands.execute:run",
        "export": "harmon.commands.export:run",
        "eval": "harmon.commands.eval:run",
        "check": "harmon.commands.check:run",
        "robots": "harmon.commands.robots:run",
        "robot": "harmon.commands.robot:app",
        "view": "harmon.commands.view:run",
        "study": "harmon.commands.study:app",
    },
)
DEBUG_FLAG = "--debug"


class Terminated(BaseException):
    """SIGTERM, raised in the main thread so that temporary outputs are removed as for Ctrl-C."""


def _terminate(signum: int, frame: Any) -> None:
    raise Terminated()


def _split_debug(argv: list[str]) -> tuple[list[str], bool]:
    """``argv`` without ``--debug`` (before a ``--``), and whether it was there."""
    end = argv.index("--") if "--" in argv else len(argv)
    kept = [a for a in argv[:end] if a != DEBUG_FLAG] + argv[end:]
    return kept, len(kept) != len(argv)


def say(kind: str, message: str) -> None:
    """One line on stderr: ``harmon: KIND: MESSAGE`` (newlines folded)."""
    print(f"harmon: {kind}: {' '.join(str(message).split())}", file=sys.stderr, flush=True)


def _discarded() -> int:
    """Unfinished outputs removed so far (none when no output was ever begun)."""
    atomic = sys.modules.get("harmon.io.atomic")
    return atomic.discarded() if atomic is not None else 0


def _stopped(how: str, before: int) -> str:
    removed = "; the unfinished output was removed" if _discarded() > before else ""
    return f"stopped by {how}{removed}"


def main(argv: list[str] | None = None) -> int:
    args, debug = _split_debug(list(sys.argv[1:] if argv is None else argv))
    before = _discarded()
    previous = None
    try:
        if signal.getsignal(signal.SIGTERM) is signal.SIG_DFL:
            previous = signal.signal(signal.SIGTERM, _terminate)
    except ValueError:  # not the main thread (a test runner): keep the default
        pass
    try:
        with watching():
            from harmon.commands.app import run_app

            return run_app(args, debug=debug)
    except Exception as exc:  # only while importing: run_app turns every error into an exit code
        if not interrupted(exc):
            raise
        say("interrupted", _stopped("Ctrl-C", before))
        return 130
    except KeyboardInterrupt:
        say("interrupted", _stopped("Ctrl-C", before))
        return 130
    except Terminated:
        say("terminated", _stopped("SIGTERM", before))
        return 143
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def entry() -> None:
    """The ``harmon`` executable: :func:`main`, then exit without waiting for a request still in flight.

    After Ctrl-C the temporary output is already removed; a model request on its way (which may
    take minutes to time out) must not keep the process alive, so the process ends at once. Once
    ``main`` has returned, the outputs are in place or removed: a late Ctrl-C has nothing left to stop
    and is ignored during the interpreter's teardown.
    """
    code = main()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if code in (130, 143):  # interrupted, output cleaned up: end now, not after the interpreter's teardown
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    sys.exit(code)


if __name__ == "__main__":  # pragma: no cover
    entry()
