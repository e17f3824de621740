"""What every export format provides: a check of the robot, one clip's files, a dataset's extra files.

A format is a small class (one module per format in ``harmon.export``) registered by name in
``harmon.export.formats``. The library hands it a loaded ``RobotModel`` and a ``RobotMotion``;
formats that carry body states build a ``Trajectory`` (``harmon.export.trajectory``) from them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

if TYPE_CHECKING:  # the registry names formats without loading the kinematics libraries
    from harmon.robots.model import RobotModel
    from harmon.types import RobotMotion


@dataclass(frozen=True)
class ClipFiles:
    """The files one clip became, relative to the export folder."""

    name: str  # the clip's name (file stem or folder)
    files: tuple[str, ...]  # paths relative to the export folder
    frames: int
    fps: float  # [Hz]
    source: str = ""  # the motion file it was made from
    extra: dict[str, Any] = field(default_factory=dict)  # format-specific facts for the manifest

    def as_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "files": list(self.files),
            "frames": self.frames,
            "fps": self.fps,
            "duration_s": round((self.frames - 1) / self.fps, 6) if self.frames else 0.0,
            "source": self.source,
            **self.extra,
        }


class Exporter:
    """Base of the export formats. Subclasses set the class attributes and :meth:`write_clip`."""

    name: ClassVar[str]
    default_fps: ClassVar[float | None] = None  # [Hz]; None keeps the motion's own rate
    fixed_fps: ClassVar[bool] = False  # the format's reader assumes ``default_fps``; another rate is refused
    suffix: ClassVar[str] = ""  # the clip's file suffix ("" for a folder per clip)

    def check(self, robot: RobotModel) -> None:
        """Raise :class:`FormatRobotError` (or a missing dependency) before any work when the format
        cannot describe ``robot``; the default accepts every robot."""

    def layout(self, robot: RobotModel) -> dict[str, Any]:
        """Conventions of the files (joint and body order, quaternion order, frames), for the manifest."""
        return {}

    def write_clip(self, motion: RobotMotion, robot: RobotModel, fps: float, out: Path, name: str) -> ClipFiles:
        """Write ``motion`` at ``fps`` [Hz] as clip ``name`` into the folder ``out``."""
        raise NotImplementedError

    def write_extras(self, out: Path, clips: list[ClipFiles], robot: RobotModel, *, dataset: bool) -> tuple[str, ...]:
        """Files the export gets besides its clips (a sidecar, a dataset's packed layout), written after
        every clip; relative paths. ``dataset``: the clips come from a batch."""
        return ()


def relative(paths: list[Path], out: Path) -> tuple[str, ...]:
    return tuple(p.relative_to(out).as_posix() for p in paths)


__all__ = ["ClipFiles", "Exporter", "relative"]
