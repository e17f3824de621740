"""Which editing modes a study compares (``harmon study make --modes``)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from harmon.configs import option
from harmon.errors import InputError, UnknownNameError


@dataclass(frozen=True)
class StudyConfig:
    """Which editing modes a study compares."""

    modes: str = option(
        "harmon,retarget-only,vlm-only",
        help="Comma-separated editing modes to compare, e.g. harmon,retarget-only,vlm-only.",
    )

    def __post_init__(self) -> None:
        check_modes(self.names)

    @property
    def names(self) -> list[str]:
        return [m.strip() for m in self.modes.split(",") if m.strip()]


def check_modes(modes: Sequence[str]) -> list[str]:
    from harmon.edit.modes import MODES

    valid = [*MODES, "none"]
    if not modes:
        raise InputError("--modes", "name at least one mode")
    for mode in modes:
        if mode not in valid:
            raise UnknownNameError("editing mode", mode, valid)
    if len(set(modes)) != len(modes):
        raise InputError("--modes", f"a mode is named twice: {','.join(modes)}")
    return list(modes)


__all__ = ["StudyConfig", "check_modes"]
