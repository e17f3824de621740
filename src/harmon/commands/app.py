"""The typer application: the registered commands, ``--version``, and how each way of failing is shown."""

from __future__ import annotations

import logging
import sys
import traceback
from typing import Annotated

import typer
from typer._click.core import Command, Context
from typer._click.exceptions import ClickException, NoArgsIsHelpError, NoSuchOption
from typer.main import get_command

from harmon import __version__
from harmon.cli import COMMANDS, DEBUG_FLAG, say
from harmon.errors import HarmonError
from harmon.interrupts import interrupted

HELP = (
    "Language to whole-body humanoid motion for the Fourier GR1 and other humanoids: generate, retarget, render, "
    "execute, eval; robots and robot for the robots. "
    f"Every failure is one line on stderr and exit code 2; {DEBUG_FLAG} (anywhere) shows the traceback."
)


class _Levels(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        message = " ".join(super().format(record).split())
        return f"harmon: {record.levelname.lower()}: {message}"


def _configure_logging(debug: bool) -> None:
    root = logging.getLogger()
    if not root.handlers:  # a host program (or pytest) that set up logging keeps its own
        handler = logging.StreamHandler(sys.stderr)
        handler.setFormatter(_Levels("%(message)s" if not debug else "%(name)s: %(message)s"))
        root.addHandler(handler)
    root.setLevel(logging.DEBUG if debug else logging.WARNING)
    logging.captureWarnings(True)
    # library warnings (numpy, third-party deprecations) are for developers: shown with --debug only
    logging.getLogger("py.warnings").setLevel(logging.DEBUG if debug else logging.ERROR)


def _version(value: bool) -> None:
    if value:
        print(f"harmon {__version__}")
        raise typer.Exit()


def build_app() -> typer.Typer:
    app = typer.Typer(
        name="harmon", help=HELP, no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False
    )

    @app.callback()
    def root(
        version: Annotated[
            bool,
            typer.Option("--version", help="Print the version and exit.", is_eager=True, callback=_version, metavar=""),
        ] = False,
        debug: Annotated[
            bool,
            typer.Option(
                DEBUG_FLAG, help="On a failure, also print the traceback (may follow any command).", metavar=""
            ),
        ] = False,
    ) -> None:
        """Harmon."""

    for name in COMMANDS:
        target = COMMANDS.load(name)
        if isinstance(target, typer.Typer):
            app.add_typer(target, name=name)
        else:
            app.command(name, help=target.__doc__)(target)
    return app


def _flags_without_values(command: Command) -> None:
    """``--help`` shows no ``<bool>`` value column, in every command."""
    option = command.get_help_option(Context(command))
    if option is not None:
        option.metavar = ""
    for sub in getattr(command, "commands", {}).values():
        _flags_without_values(sub)


def _invoke(app: typer.Typer, args: list[str]) -> int:
    command = get_command(app)
    _flags_without_values(command)
    try:
        with command.make_context("harmon", args) as ctx:
            command.invoke(ctx)
    except NoArgsIsHelpError as exc:
        print(exc.format_message())
        return 0
    except typer.Exit as exc:
        return int(exc.exit_code)
    except typer.Abort:
        say("interrupted", "aborted")
        return 130
    except NoSuchOption as exc:
        looks_like_text = exc.option_name[1:2].isdigit() or " " in exc.option_name
        hint = "; a TEXT that begins with '-' goes after '--'" if looks_like_text else ""
        say("error", exc.format_message() + hint)
        return 2
    except ClickException as exc:
        say("error", exc.format_message())
        return 2
    return 0


def _describe(exc: BaseException) -> tuple[str, str]:
    """(kind, one line) for an exception that reached the command line."""
    if isinstance(exc, HarmonError):
        return "error", str(exc)
    if isinstance(exc, OSError):
        where = f"{exc.filename}: " if exc.filename else ""
        return "error", f"{where}{exc.strerror or exc}"
    if isinstance(exc, MemoryError):
        return "error", "out of memory"
    return "internal error", f"{type(exc).__name__}: {exc} (a bug; run again with {DEBUG_FLAG} for the traceback)"


def run_app(args: list[str], *, debug: bool = False, app: typer.Typer | None = None) -> int:
    """Run the command line ``args`` (of ``app``, default the ``harmon`` commands); the exit code
    (see :mod:`harmon.cli`)."""
    _configure_logging(debug)
    try:
        return _invoke(app or build_app(), args)
    except (KeyboardInterrupt, SystemExit):
        if debug:
            traceback.print_exc()
        raise
    except BrokenPipeError:  # stdout closed early (harmon ... | head)
        return 0
    except Exception as exc:
        if debug:
            traceback.print_exc()
        if interrupted(exc):
            raise KeyboardInterrupt() from exc
        kind, line = _describe(exc)
        say(kind, line)
        return 2
