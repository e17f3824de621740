"""The dynamics filter's options in one typed value, recorded in ``report.json``."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, Literal

OnOff = Literal["on", "off"]


@dataclass(frozen=True)
class DynamicsConfig:
    """Options of the dynamics filter that follows retargeting."""

    dynamics: OnOff = "on"
    """Dynamics filter after retargeting: on re-plans the pelvis and centre-of-mass path over the
    contact schedule (ZMP preview control, double support, ballistic flights) so the robot can
    perform the motion; off keeps the IK's motion as it is."""

    zmp_margin: float = 0.015
    """[m] The planned ZMP stays at least this far inside the edge of the support polygon."""

    preview_s: float = 1.6
    """[s] How far ahead the preview controller reads the ZMP reference."""

    jerk_cost: float = 1e-6
    """Weight of the change of CoM jerk against the ZMP error [m^2 s^6 / m^2] (Kajita's R, Q = 1)."""

    @property
    def enabled(self) -> bool:
        return self.dynamics == "on"

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


__all__ = ["DynamicsConfig", "OnOff"]
