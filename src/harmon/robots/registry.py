"""Robots by name or by spec file.

Built-in robots are the TOML files in ``specs/``; ``get_spec("gr3")`` reads one. A user's robot is
given by the path of its spec (``get_spec("my_robot/spec.toml")``): once read, its ``name`` is
known to this process too, so that a motion carrying that name (``RobotMotion.robot``) finds its
robot again in later stages.
"""

from __future__ import annotations

import logging
import tomllib
from functools import cache
from pathlib import Path

from harmon.errors import UnknownNameError
from harmon.robots.spec import RobotSpec, SpecError, validate_spec

log = logging.getLogger(__name__)

SPEC_DIR = Path(__file__).parent / "specs"

_USER_SPECS: dict[str, RobotSpec] = {}  # name -> the user spec read last under that name


class UnknownRobotError(UnknownNameError):
    """Neither a built-in robot nor a spec read in this process; says how to give a spec file."""

    def __init__(self, name: str, valid: list[str]) -> None:
        super().__init__("robot", name, valid)
        self.args = (f"{self.args[0]}; or give the path of a robot spec (PATH/spec.toml, see `harmon robot init`)",)


def available() -> list[str]:
    """Names of the built-in robots."""
    return sorted(p.stem for p in SPEC_DIR.glob("*.toml"))


def is_spec_path(robot: str) -> bool:
    """Whether ``robot`` names a spec file rather than a registered robot."""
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
    """The spec of a built-in robot name, of a spec file path, or of a user robot read before."""
    if is_spec_path(robot):
        spec = read_spec(robot)
        if spec.name in available():
            raise SpecError(spec.label, "name", f"{spec.name!r} is a built-in robot's name; choose another")
        previous = _USER_SPECS.get(spec.name)
        if previous is not None and previous.spec_file != spec.spec_file:
            log.info("robot %r now comes from %s (was %s)", spec.name, spec.spec_file, previous.spec_file)
        _USER_SPECS[spec.name] = spec
        return spec
    if robot in available():
        return _builtin(robot)
    if robot in _USER_SPECS:
        return _USER_SPECS[robot]
    raise UnknownRobotError(robot, available() + sorted(_USER_SPECS))
