"""Exception root of Harmon. Every error carries the data needed to act on it.

The CLI turns any ``HarmonError`` into one line on stderr and exit code 2.
"""

from __future__ import annotations

from collections.abc import Iterable


class HarmonError(Exception):
    """Base class of every error Harmon raises on purpose."""


class InputError(HarmonError):
    """A user-supplied file or value cannot be used."""

    def __init__(self, source: str, problem: str) -> None:
        self.source = source
        self.problem = problem
        super().__init__(f"{source}: {problem}")


class MotionFormatError(InputError):
    """A motion file is malformed (truncated, wrong shape, NaN, ...)."""


class UnknownNameError(HarmonError):
    """A name (robot, joint, format, backend, ...) is not among the valid choices."""

    def __init__(self, kind: str, name: str, valid: Iterable[str]) -> None:
        self.kind = kind
        self.name = name
        self.valid = sorted(valid)
        shown = ", ".join(self.valid[:30]) + (" ..." if len(self.valid) > 30 else "")
        super().__init__(f"unknown {kind} {name!r}; valid: {shown}")


class ShapeError(HarmonError):
    """An array does not have the shape a stage expects."""

    def __init__(self, what: str, expected: str, got: tuple[int, ...]) -> None:
        self.what = what
        self.expected = expected
        self.got = got
        super().__init__(f"{what} must have shape {expected}, got {got}")


class MissingDependencyError(HarmonError):
    """An optional feature needs a package or a user file that is not there."""

    def __init__(self, feature: str, remedy: str) -> None:
        self.feature = feature
        self.remedy = remedy
        super().__init__(f"{feature} needs {remedy}")


class CheckpointError(InputError):
    """A model checkpoint does not fit the architecture its options declare."""

    def __init__(self, source: str, problem: str, missing: Iterable[str] = (), unexpected: Iterable[str] = ()) -> None:
        self.missing = list(missing)
        self.unexpected = list(unexpected)
        super().__init__(source, problem)


class FormatRobotError(HarmonError):
    """An export format cannot describe this robot (e.g. the format fixes the joint count)."""

    def __init__(self, format: str, robot: str, problem: str) -> None:
        self.format = format
        self.robot = robot
        self.problem = problem
        super().__init__(f"--format {format} cannot describe robot {robot!r}: {problem}")
