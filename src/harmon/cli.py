"""The ``harmon`` command. Commands live in ``harmon.commands``; this file only wires them.

Any ``HarmonError`` becomes one line on stderr and exit code 2.
"""

from __future__ import annotations

import importlib
import logging
import sys

import typer

from harmon.errors import HarmonError

app = typer.Typer(
    name="harmon",
    help="Language to whole-body humanoid motion for the Fourier GR1 and other humanoids.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

# command name -> module in harmon.commands defining ``run``
COMMANDS: dict[str, str] = {
    "retarget": "retarget",
    "generate": "generate",
    "eval": "eval",
    "execute": "execute",
    "render": "render",
    "check": "check",
    "robots": "robots",
    "view": "view",
}
# command group name -> module in harmon.commands defining a typer ``app``
GROUPS: dict[str, str] = {"robot": "robot", "study": "study"}


def _register() -> None:
    for name, module in COMMANDS.items():
        mod = importlib.import_module(f"harmon.commands.{module}")
        app.command(name, help=mod.run.__doc__)(mod.run)
    for name, module in GROUPS.items():
        app.add_typer(importlib.import_module(f"harmon.commands.{module}").app, name=name)


_register()


def main(argv: list[str] | None = None) -> int:
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    try:
        code = app(args=argv, standalone_mode=False)  # a command's typer.Exit(code) comes back here
    except HarmonError as exc:
        print(f"harmon: error: {exc}", file=sys.stderr)
        return 2
    except typer.Abort:
        print("harmon: aborted", file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print("harmon: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:
        # usage errors of the command-line parser (click's, bundled or not, or typer's Exit)
        if hasattr(exc, "exit_code") and not hasattr(exc, "format_message"):
            return int(exc.exit_code or 0)
        if hasattr(exc, "format_message"):
            print(f"harmon: error: {exc.format_message()}", file=sys.stderr)
            return 2
        raise
    return code if isinstance(code, int) else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
