"""Command-line options made from configs: a command names the configs it takes, the flags follow.

A command is a function decorated with :func:`takes`; its own parameters are its arguments
(``TEXT``, ``INPUT``), ``--out`` and ``--force``, and one ``configs: Configs``. Every other flag
comes from the fields of the configs it names (see :mod:`harmon.configs`): the flag's name, type,
choices, default and help are the field's, ``--help`` groups them by config, and the values are
checked by the config itself when it is built. A :class:`Part` may apply only ``when`` another
option has some value (``ExecuteConfig`` with ``--execute``, ``MdmConfig`` with ``--generator
mdm``); a flag given where none of its configs applies, or where its own ``when`` fails, is refused
in one line naming the flag and when it applies. The command then receives the built configs
(``configs.get(RenderConfig)``; a config that does not apply is ``None``) and makes one library call.

Adding an option to a command is adding a field to one of its configs; adding a config to a
command is one more :class:`Part`.
"""

from __future__ import annotations

import functools
import inspect
import typing
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer
from typer._click.core import ParameterSource
from typer._click.globals import get_current_context

from harmon.configs import REQUIRED, Declared, When, check_fields, declared, range_text, read_paths
from harmon.errors import InputError

C = TypeVar("C")
F = TypeVar("F", bound=Callable[..., Any])


@dataclass(frozen=True)
class Part:
    """A config a command takes; ``title`` names its panel in ``--help``.

    ``when``: the config applies only then (else it is ``None`` and its flags are refused);
    ``only``: the fields of the config this command offers (default: every option).
    """

    cls: type
    title: str
    when: When | None = None
    only: tuple[str, ...] = ()

    @property
    def options(self) -> tuple[Declared, ...]:
        items = declared(self.cls)
        if not self.only:
            return items
        missing = set(self.only) - {d.name for d in items}
        if missing:
            raise ValueError(f"{self.cls.__name__} has no option(s) {sorted(missing)}")
        return tuple(d for d in items if d.name in self.only)


@dataclass(frozen=True)
class _Flag:
    """One generated option and the parts that declare it (a field shared by subclasses)."""

    item: Declared
    parts: tuple[Part, ...]

    @property
    def panel(self) -> str:
        titles = " / ".join(dict.fromkeys(p.title for p in self.parts))
        said = _merged([p.when for p in self.parts])
        return f"{titles} ({said})" if said else titles


def _merged(conditions: list[When | None]) -> str:
    """How a flag of several configs says when it applies ("with --generator mdm or momask")."""
    if any(c is None for c in conditions):
        return ""
    whens = [c for c in conditions if c is not None]
    if len({c.name for c in whens}) == 1 and all(c.values and not c.text for c in whens):
        values = tuple(dict.fromkeys(v for c in whens for v in c.values))
        return When(whens[0].name, values).said
    return " or ".join(dict.fromkeys(c.said for c in whens))


@dataclass
class Configs:
    """The configs a command was given, built from its command line."""

    built: dict[type, Any] = field(default_factory=dict)  # None where a part does not apply

    def get(self, cls: type[C]) -> C:
        """The config of class ``cls`` (it applies: see :meth:`optional` otherwise)."""
        value = self.built[cls]
        if value is None:
            raise LookupError(f"{cls.__name__} does not apply to this command line")
        return typing.cast(C, value)

    def optional(self, cls: type[C]) -> C | None:
        return typing.cast("C | None", self.built.get(cls))

    def first(self, classes: Iterable[type]) -> Any:
        """The one config of ``classes`` that applies (e.g. the chosen generator's)."""
        return next(self.built[c] for c in classes if self.built.get(c) is not None)

    def inputs(self) -> list[Path]:
        """The files and folders the configs name for reading (``--out`` must not replace one)."""
        return [p for value in self.built.values() if value is not None for p in read_paths(value)]


def _flags(parts: tuple[Part, ...]) -> dict[str, _Flag]:
    flags: dict[str, _Flag] = {}
    for part in parts:
        for item in part.options:
            known = flags.get(item.name)
            if known is not None and known.item.spec != item.spec:
                raise ValueError(f"option {item.name!r} is declared twice with different specs")
            flags[item.name] = _Flag(item, (*known.parts, part) if known else (part,))
    return flags


def _help(item: Declared) -> str:
    shown = range_text(item.spec)
    return f"{item.spec.help} \\[range: {shown}]" if shown else item.spec.help


def _parameter(flag: _Flag) -> inspect.Parameter:
    item = flag.item
    is_flag = item.type is bool
    decls = [item.spec.flag] if item.spec.flag else ([item.flag] if is_flag else [])
    metavar = "" if is_flag and "/" not in item.spec.flag else item.spec.metavar
    info = typer.Option(*decls, help=_help(item), metavar=metavar, rich_help_panel=flag.panel)
    default = inspect.Parameter.empty if item.default is REQUIRED else item.default  # typer: a required option
    return inspect.Parameter(
        item.name, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=Annotated[item.type, info]
    )


def _applies(flag: _Flag, values: dict[str, Any], active: dict[int, bool]) -> str | None:
    """None when ``flag`` applies with these values, else when it would."""
    if not any(active[id(p)] for p in flag.parts):
        return _merged([p.when for p in flag.parts if not active[id(p)]])
    when = flag.item.spec.when
    if when is not None and when.name in values and not when.holds(values[when.name]):
        return when.said
    return None


def resolve(parts: tuple[Part, ...], values: dict[str, Any], given: Callable[[str], bool]) -> Configs:
    """Refuse flags that do not apply, then build every config that applies from ``values``."""
    active = {id(p): p.when is None or p.when.holds(values[p.when.name]) for p in parts}
    for name, flag in _flags(parts).items():
        when = _applies(flag, values, active) if given(name) else None
        if when is not None:
            raise InputError(flag.item.flag, f"applies only {when}")
    configs = Configs()
    for part in parts:
        chosen = {d.name: values[d.name] for d in part.options}
        built = part.cls(**chosen) if active[id(part)] else None
        if built is not None:
            check_fields(built)  # also for a config whose own __post_init__ does not
        configs.built[part.cls] = built
    return configs


def _given(name: str) -> bool:
    return get_current_context().get_parameter_source(name) is ParameterSource.COMMANDLINE


def takes(*parts: Part) -> Callable[[F], F]:
    """Give the decorated command every option of ``parts`` and a ``configs: Configs`` argument."""

    def decorate(command: F) -> F:
        hints = typing.get_type_hints(command, include_extras=True)
        signature = inspect.signature(command)
        own = [p.replace(annotation=hints.get(p.name, p.annotation)) for p in signature.parameters.values()]
        own = [p for p in own if p.name != "configs"]
        generated = [_parameter(flag) for flag in _flags(parts).values()]
        clash = {p.name for p in own} & {p.name for p in generated}
        if clash:
            raise ValueError(f"{command.__name__}: parameters {sorted(clash)} are also config options")
        names = {p.name for p in generated}

        @functools.wraps(command)
        def run(**values: Any) -> Any:
            configs = resolve(parts, values, _given)
            return command(**{k: v for k, v in values.items() if k not in names}, configs=configs)

        run.__signature__ = signature.replace(parameters=[*own, *generated])  # type: ignore[attr-defined]
        run.parts = parts  # type: ignore[attr-defined]  # what the command takes, for --help and tests
        run.__annotations__ = {p.name: p.annotation for p in [*own, *generated]}
        del run.__wrapped__  # typer reads the signature above, not the command's
        return typing.cast(F, run)

    return decorate


__all__ = ["Configs", "Part", "resolve", "takes"]
