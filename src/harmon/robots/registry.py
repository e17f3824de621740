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


def spec_reference(spec: RobotSpec) -> str | None:
    """What a report records to find a user's robot again: its spec file (None for a built-in)."""
    return None if spec.name in available() else str(spec.spec_file)


def recall_robot(name: str, folder: Path, spec: str | None = None) -> RobotSpec:
    """The spec of robot ``name`` for a motion saved in ``folder``: ``spec`` (a name or spec path) when
    given, else the built-in or already known robot, else the spec file that the run which wrote the
    motion recorded in ``folder/report.json`` (``robot_spec``)."""
    import json

    if spec is None and name not in available() and name not in _USER_SPECS:
        report = Path(folder) / "report.json"
        try:
            spec = json.loads(report.read_text()).get("robot_spec") if report.is_file() else None
        except (OSError, ValueError, AttributeError):
            spec = None
        if not spec:
            raise UnknownRobotError(name, available() + sorted(_USER_SPECS))
    found = get_spec(spec or name)
    if found.name != name:
        raise SpecError(found.label, "name", f"is {found.name!r}, but the motion is for robot {name!r}")
    return found
