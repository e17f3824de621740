"""Where ``harmon view`` serves the viewer, or the page it writes instead."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from harmon.configs import check_fields, option


@dataclass(frozen=True)
class ViewConfig:
    """The viewer's address, or a self-contained page instead of a server."""

    port: int = option(8080, help="Port of the viewer (the next free one if it is taken).", low=1, high=65535)
    host: str = option("127.0.0.1", help="Address to listen on; 127.0.0.1 keeps the viewer to this machine.")
    export: Path | None = option(
        None,
        help="Write one self-contained HTML page playing the motions (opens offline in any browser) and exit.",
    )

    def __post_init__(self) -> None:
        check_fields(self)


__all__ = ["ViewConfig"]
