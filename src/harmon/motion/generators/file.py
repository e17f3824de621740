"""The ``file`` generator: a motion someone else made (MDM, MoMask, T2M-GPT, motion capture), imported.

The description given is attached to the motion (the file's own prompt, e.g. MDM's, is used when the
description is empty). With a duration, the motion is trimmed or looped like a library clip.
"""

from __future__ import annotations

import typing
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from harmon.configs import configured, option
from harmon.errors import InputError

if TYPE_CHECKING:
    from harmon.motion.generators.base import GeneratedMotion


@dataclass(frozen=True)
class FileConfig:
    """The file generator: the motion file and the options of :func:`harmon.motion.load_motion`."""

    motion_file: Path | None = option(None, help="Motion file, for --generator file.", reads=True)
    format: str = "auto"
    sample: int | None = None  # which MDM sample (default 0)
    smpl_model: Path | str | None = None  # SMPL model .npz (AMASS)
    bvh_map: Path | str | dict[str, Any] | None = None  # preset name, JSON mapping file or dict (BVH)
    fps: float | None = None  # [Hz] overrides the file's frame rate

    def __post_init__(self) -> None:
        if self.motion_file is None:
            raise InputError("--motion-file", "the file generator needs a motion: pass --motion-file PATH")


class FileGenerator:
    """Imports ``motion_file`` with :func:`harmon.motion.load_motion` (same options)."""

    name = "file"

    def __init__(self, config: FileConfig | None = None, /, **options: Any) -> None:
        self.config = configured(FileConfig, config, options, self.name)
        self.motion_file = Path(typing.cast(Path, self.config.motion_file))
        c = self.config
        self.options: dict[str, Any] = {
            "format": c.format,
            "sample": c.sample,
            "smpl_model": c.smpl_model,
            "bvh_map": c.bvh_map,
            "fps": c.fps,
        }

    def generate(self, text: str, duration: float | None = None, seed: int = 0) -> GeneratedMotion:
        from harmon.motion.generators.base import GeneratedMotion
        from harmon.motion.generators.fit import fit_duration
        from harmon.motion.importers import detect_format, load_motion

        motion = load_motion(self.motion_file, **self.options)
        file_text = motion.text
        motion, fit = fit_duration(motion, duration)
        fmt = self.options["format"]
        plan = {
            "generator": self.name,
            "motion_file": str(self.motion_file),
            "format": detect_format(self.motion_file)[0] if fmt == "auto" else fmt,
            "sample": self.options["sample"],
            "file_text": file_text,
            "text": text,
            "fps": motion.fps,
            "duration": round(motion.duration, 4),
            **fit,
        }
        return GeneratedMotion(human=replace(motion, text=text or file_text), plan=plan)
