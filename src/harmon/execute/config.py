"""The execution stage's options, and those of the ``grx`` robot backend."""

from __future__ import annotations

from dataclasses import dataclass

from harmon.choices import BackendName, SimBase
from harmon.configs import When, check_fields, option

MIN_RATE, MAX_RATE = 1.0, 1000.0  # [Hz] control rates accepted


@dataclass(frozen=True)
class ExecuteConfig:
    """How a motion becomes commands and targets, and where they go."""

    rate: float = option(
        50.0, help="Control rate of commands and targets [Hz].", metavar="HZ", low=MIN_RATE, high=MAX_RATE, unit="Hz"
    )
    sim: bool = option(False, help="Play the targets in a MuJoCo simulation (physics) and render it.")
    no_video: bool = option(
        False, help="With --sim: skip the simulation video.", when=When("sim", (True,), text="with --sim")
    )
    sim_base: SimBase = option(
        "free",
        help="With --sim: free (the robot on its own feet under the whole-body controller) or welded "
        "(kinematic playback: the pelvis held on the planned path).",
        flag="--sim-base",
        when=When("sim", (True,), text="with --sim"),
    )
    backend: BackendName = option(
        "dry-run",
        help="Where the stream goes: dry-run checks and logs it, grx sends it to a GR1.",
        flag="--robot-backend",
    )

    def __post_init__(self) -> None:
        check_fields(self)

    @property
    def video(self) -> bool:
        return not self.no_video


@dataclass(frozen=True)
class GrxConfig:
    """Where the ``grx`` backend finds the robot (Fourier's GRx server, over Zenoh)."""

    server_ip: str = option(
        "localhost", help="IP address of the robot's grx server (grx backend).", flag="--grx-server", metavar="HOST"
    )
    namespace: str = option(
        "gr", help="Zenoh namespace of the robot (grx backend).", flag="--grx-namespace", metavar="NAME"
    )


__all__ = ["MAX_RATE", "MIN_RATE", "ExecuteConfig", "GrxConfig"]
