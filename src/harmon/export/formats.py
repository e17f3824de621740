"""The export formats by name (``harmon export --format``); each is imported only when used."""

from __future__ import annotations

from typing import TYPE_CHECKING

from harmon.registry import Registry

if TYPE_CHECKING:
    from harmon.export.base import Exporter

FORMATS: Registry[Exporter] = Registry(
    "export format",
    {
        "mjlab": "harmon.export.mjlab:MJLAB",
        "beyondmimic": "harmon.export.beyondmimic:BEYONDMIMIC",
        "unitree-csv": "harmon.export.beyondmimic:BEYONDMIMIC",
        "holosoma": "harmon.export.holosoma:HOLOSOMA",
        "protomotions": "harmon.export.protomotions:PROTOMOTIONS",
        "sonic": "harmon.export.sonic:SONIC",
        "gmr": "harmon.export.gmr:GMR",
        "csv": "harmon.export.plain_csv:CSV",
    },
)

__all__ = ["FORMATS"]
