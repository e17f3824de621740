"""A component's options, declared once: the fields of a frozen dataclass beside the component.

Each option is one field made with :func:`option`: its name, type and default, a help text, and
what it accepts (a ``Literal`` type lists the choices; ``low`` / ``high`` bound a number). The
same declaration gives the command line its flag and ``--help`` (``harmon.commands.flags``), the
library its validation (:func:`check_fields`, called by the config's ``__post_init__``) and
``config.json`` its entry (the config as written by :func:`harmon.io.config.plain`)::

    @dataclass(frozen=True)
    class RenderConfig:
        size: int = option(480, help="Image side in pixels (square images).", low=16, high=4096, unit="pixels")

        def __post_init__(self) -> None:
            check_fields(self)

Adding an option is adding one field: the flag is ``--`` and the field name with dashes
(``no_video`` -> ``--no-video``) unless ``flag`` says otherwise (``"--video/--no-video"`` for an
on/off pair). ``when`` makes it apply only when another option has some value (``--fps`` only with
a video); a command refuses it, in one line, when it is given where it does not apply. A field
made with ``dataclasses.field`` is an option of the library only (no flag), still validated by
its own code and still written to ``config.json``. ``option(REQUIRED, ...)`` is an option without a
default: the command line must give it (``harmon export --format``), and so must a library caller.

Light to import: ``harmon --help`` reads every config.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, TypeVar

from harmon.errors import InputError

C = TypeVar("C")
METADATA_KEY = "harmon.option"
REQUIRED: Any = dataclasses.MISSING  # the default of an option that must be given (the field has none)


@dataclass(frozen=True)
class When:
    """An option applies only when option ``name`` has one of ``values`` (or passes ``test``).

    ``text`` says when, as refusals and ``--help`` show it ("with --execute"); by default it is
    made from the values ("with --generator mdm").
    """

    name: str  # the field the condition reads, in the same command
    values: tuple[Any, ...] = ()
    test: Callable[[Any], bool] | None = None  # instead of values
    text: str = ""

    def holds(self, value: Any) -> bool:
        return self.test(value) if self.test is not None else value in self.values

    @property
    def said(self) -> str:
        if self.text:
            return self.text
        return f"with {flag_of(self.name)} {' or '.join(str(v) for v in self.values)}"


@dataclass(frozen=True)
class Option:
    """What a field's flag shows and accepts (see the module docstring)."""

    help: str
    flag: str = ""  # "--llm-base-url", or "--video/--no-video"; default --field-name
    metavar: str | None = None
    low: float | None = None  # inclusive bounds of a number
    high: float | None = None
    unit: str = ""  # said after the bounds: "seconds", "Hz", "pixels"
    when: When | None = None
    reads: bool = False  # a file or folder the run reads (an --out may never replace it)


def option(
    default: Any,
    *,
    help: str,
    flag: str = "",
    metavar: str | None = None,
    low: float | None = None,
    high: float | None = None,
    unit: str = "",
    when: When | None = None,
    reads: bool = False,
) -> Any:
    """A dataclass field that is also a command-line option (see the module docstring)."""
    spec = Option(help, flag, metavar, low, high, unit, when, reads)
    return dataclasses.field(default=default, metadata={METADATA_KEY: spec})


def flag_of(name: str, spec: Option | None = None) -> str:
    """The flag of field ``name`` as a user types it: ``--motion-file``, ``--video``."""
    if spec is not None and spec.flag:
        return spec.flag.split("/")[0]
    return "--" + name.replace("_", "-")


@dataclass(frozen=True)
class Declared:
    """One option of a config class: the field's name, its resolved type, default and spec."""

    name: str
    type: Any
    default: Any
    spec: Option

    @property
    def flag(self) -> str:
        return flag_of(self.name, self.spec)

    @property
    def choices(self) -> tuple[Any, ...]:
        return literal_choices(self.type)


_DECLARED: dict[type, tuple[Declared, ...]] = {}


def declared(cls: type) -> tuple[Declared, ...]:
    """The options of config class ``cls`` in field order (fields made with :func:`option`)."""
    if cls not in _DECLARED:
        hints = typing.get_type_hints(cls)
        found = []
        for f in dataclasses.fields(cls):
            spec = f.metadata.get(METADATA_KEY)
            if spec is not None:
                found.append(Declared(f.name, hints[f.name], f.default, spec))
        _DECLARED[cls] = tuple(found)
    return _DECLARED[cls]


def literal_choices(tp: Any) -> tuple[Any, ...]:
    """The values of a ``Literal`` type (also inside ``X | None``); empty for any other type."""
    if typing.get_origin(tp) is Literal:
        values: list[Any] = []
        for arg in typing.get_args(tp):
            values.extend(literal_choices(arg) if typing.get_origin(arg) is Literal else [arg])
        return tuple(values)
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        return tuple(v for arg in typing.get_args(tp) for v in literal_choices(arg))
    return ()


def _range_text(spec: Option) -> str:
    unit = f" {spec.unit}" if spec.unit else ""
    if spec.low is not None and spec.high is not None:
        return f"between {spec.low:g} and {spec.high:g}{unit}"
    if spec.low is not None:
        return f"at least {spec.low:g}{unit}"
    return f"at most {spec.high:g}{unit}"


def range_text(spec: Option) -> str:
    """ "1 to 64 pixels": the accepted range of a number, for ``--help`` (empty without bounds)."""
    if spec.low is None and spec.high is None:
        return ""
    return _range_text(spec).replace("between ", "").replace(" and ", " to ", 1)


def _check_one(item: Declared, value: Any) -> None:
    if value is None:
        return
    if item.choices:
        if value not in item.choices:
            shown = ", ".join(str(c) for c in item.choices)
            raise InputError(item.flag, f"must be one of {shown}; got {value!r}")
        return
    if item.spec.low is None and item.spec.high is None:
        return
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InputError(item.flag, f"must be a number, got {value!r}")
    low = -math.inf if item.spec.low is None else item.spec.low
    high = math.inf if item.spec.high is None else item.spec.high
    if not (math.isfinite(value) and low <= value <= high):
        raise InputError(item.flag, f"must be {_range_text(item.spec)}, got {value:g}")


def check_fields(config: Any) -> None:
    """Refuse a value outside its field's choices or range (``InputError`` naming the flag)."""
    for item in declared(type(config)):
        _check_one(item, getattr(config, item.name))


def config_from(cls: type[C], options: Mapping[str, Any], owner: str) -> C:
    """``cls(**options)``; an option ``cls`` does not have is refused, naming the valid ones."""
    names = [f.name for f in dataclasses.fields(cls)]  # type: ignore[arg-type]
    unknown = sorted(set(options) - set(names))
    if unknown:
        raise InputError(owner, f"unknown option(s) {unknown}; valid: {', '.join(names)}")
    return cls(**options)


def configured(cls: type[C], config: C | None, options: Mapping[str, Any], owner: str) -> C:
    """A component's config: ``config`` itself, or one made from keyword ``options`` (not both)."""
    if config is None:
        return config_from(cls, options, owner)
    if options:
        raise InputError(owner, f"give a {cls.__name__} or options, not both (got {sorted(options)})")
    if not isinstance(config, cls):
        raise InputError(owner, f"expected a {cls.__name__}, got {type(config).__name__}")
    return config


def read_paths(config: Any) -> list[Path]:
    """The files and folders ``config`` names for the run to read (fields declared ``reads``)."""
    found = [getattr(config, item.name) for item in declared(type(config)) if item.spec.reads]
    return [Path(p) for p in found if p is not None]


__all__ = [
    "REQUIRED",
    "Declared",
    "Option",
    "When",
    "check_fields",
    "config_from",
    "configured",
    "declared",
    "flag_of",
    "literal_choices",
    "option",
    "range_text",
    "read_paths",
]
