"""How a human motion file is read: its format and the options of :func:`harmon.motion.load_motion`."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harmon.choices import MotionFormat
from harmon.configs import check_fields, option

MIN_FPS, MAX_FPS = 1.0, 1000.0  # [Hz] frame rates accepted as --fps


@dataclass(frozen=True)
class ImportConfig:
    """The input file's format (auto: detected) and what its importer may be told (None: not given).

    Each format uses only some options (``harmon.motion.importers.OPTIONS``); another one given is
    refused once the format is known.
    """

    format: MotionFormat = option("auto", help="Input format; auto detects it.")
    sample: int | None = option(
        None, help="Sample index in an MDM results.npy (default 0); MDM input only.", metavar="N"
    )
    smpl_model: Path | None = option(
        None,
        help="SMPL model .npz (v_template, shapedirs, J_regressor, kintree_table) for AMASS input and shape fitting.",
        reads=True,
    )
    bvh_map: Path | None = option(
        None, help="JSON mapping SMPL joint names to BVH joint names, for BVH skeletons without a preset.", reads=True
    )
    fps: float | None = option(
        None,
        help="Frame rate [Hz] overriding the file's (HumanML3D and MDM store none: 20).",
        metavar="HZ",
        low=MIN_FPS,
        high=MAX_FPS,
        unit="Hz",
    )

    def __post_init__(self) -> None:
        check_fields(self)

    def keywords(self) -> dict[str, Any]:
        """The keyword options of :func:`harmon.motion.load_motion` (and ``retarget_file``)."""
        return {
            "format": self.format,
            "sample": self.sample,
            "smpl_model": self.smpl_model,
            "bvh_map": self.bvh_map,
            "fps": self.fps,
        }

    def absolute(self) -> ImportConfig:
        """The same options with absolute paths (for workers that run in another folder or machine)."""
        return ImportConfig(
            self.format,
            self.sample,
            self.smpl_model.resolve() if self.smpl_model else None,
            self.bvh_map.resolve() if self.bvh_map else None,
            self.fps,
        )


__all__ = ["MAX_FPS", "MIN_FPS", "ImportConfig"]
