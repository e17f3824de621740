"""Robots by name or by spec file.

Built-in robots are the TOML files in ``specs/``; ``get_spec("gr3")`` reads one. A user's robot is
given by the path of its spec (``get_spec("my_robot/spec.toml")``). Nothing is remembered between
calls: a stage receives the loaded ``RobotModel``, and a saved motion records its spec file
(``harmon.robots.saved``), so no name is ever looked up implicitly.
"""

from __future__ import annotations

import tomllib
from functools import cache
from pathlib import Path

from harmon.errors import UnknownNameError
from harmon.robots.spec import RobotSpec, SpecError, validate_spec

SPEC_DIR = Path(__file__).parent / "specs"


class UnknownRobotError(UnknownNameError):
    """Not a built-in robot; says how to give a spec file."""

    def __init__(self, name: str, valid: list[str]) -> None:
        super().__init__("robot", name, valid)
        self.args = (f"{self.args[0]}; or give the path of a robot spec (PATH/spec.toml, see `harmon robot init`)",)


def available() -> list[str]:
    """Names of the built-in robots."""
    return sorted(p.stem for p in SPEC_DIR.glob("*.toml"))


def is_spec_path(robot: str) -> bool:
    """Whether ``robot`` names a spec file rather than a built-in robot."""
    return robot.endswith(".toml") or "/" in robot or "\\" in robot


def read_spec(path: Path | str) -> RobotSpec:
    """Parse and validate the spec file at ``path`` (any problem is one :class:`SpecError` line)."""
    path = Path(path).expanduser().resolve()
    if not path.is_file():
        raise SpecError(str(path), "", "no such robot spec file")
    try:
        raw = tomllib.loads(path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise SpecError(str(path), "", f"not valid TOML: {exc}") from None
    return validate_spec(raw, path)


@cache
def _builtin(name: str) -> RobotSpec:
    return read_spec(SPEC_DIR / f"{name}.toml")


def get_spec(robot: str) -> RobotSpec:
    """The spec of a built-in robot name or of a spec file path."""
    if is_spec_path(robot):
        spec = read_spec(robot)
        if spec.name in available():
            raise SpecError(spec.label, "name", f"{spec.name!r} is a built-in robot's name; choose another")
        return spec
    if robot in available():
        return _builtin(robot)
    raise UnknownRobotError(robot, available())


def spec_reference(spec: RobotSpec) -> str | None:
    """What a saved file records to find a user's robot again: its spec file (None for a built-in; a
    user's spec may not take a built-in robot's name)."""
    return None if spec.name in available() else str(spec.spec_file)
