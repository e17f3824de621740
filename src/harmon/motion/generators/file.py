"""The ``file`` generator: a motion someone else made (MDM, MoMask, T2M-GPT, motion capture), imported.

The description given is attached to the motion (the file's own prompt, e.g. MDM's, is used when the
description is empty). With a duration, the motion is trimmed or looped like a library clip.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

from harmon.errors import InputError
from harmon.motion.generators.base import GeneratedMotion
from harmon.motion.generators.fit import fit_duration


class FileGenerator:
    """Imports ``motion_file`` with :func:`harmon.motion.load_motion` (same options)."""

    name = "file"

    def __init__(
        self,
        motion_file: Path | str | None = None,
        format: str = "auto",
        sample: int | None = None,
        smpl_model: Path | str | None = None,
        bvh_map: Path | str | dict[str, Any] | None = None,
        fps: float | None = None,
        **_: Any,
    ) -> None:
        if motion_file is None:
            raise InputError("motion_file", "the file generator needs a motion: pass --motion-file PATH")
        self.motion_file = Path(motion_file)
        self.options: dict[str, Any] = {
            "format": format,
            "sample": sample,
            "smpl_model": smpl_model,
            "bvh_map": bvh_map,
            "fps": fps,
        }

    def generate(self, text: str, duration: float | None = None, seed: int = 0) -> GeneratedMotion:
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
