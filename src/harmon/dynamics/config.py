"""The dynamics filter's options in one typed value, recorded in ``config.json`` and ``report.json``.

``dynamics`` is the command line's ``--dynamics on|off`` (``harmon.configs.option``); the others are
options of the library only, validated here. Light to import (``harmon --help`` reads it).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any, Literal

from harmon.configs import check_fields, option
from harmon.errors import InputError

OnOff = Literal["on", "off"]


@dataclass(frozen=True)
class DynamicsConfig:
    """Options of the dynamics filter that follows retargeting."""

    dynamics: OnOff = option(
        "on",
        help="Dynamics filter after retargeting: on re-plans the pelvis and centre of mass over the contact"
        " schedule (ZMP preview control, double support, ballistic flights) so that the robot can perform the"
        " motion; off keeps the IK's motion as it is.",
        metavar="on|off",
    )
    zmp_margin: float = field(default=0.03)  # [m] the planned ZMP keeps this far inside the support polygon's edge
    preview_s: float = field(default=1.6)  # [s] how far ahead the preview controller reads the ZMP reference
    jerk_cost: float = field(default=1e-6)  # [s^6] weight of the change of CoM jerk (Kajita's R; Q = 1)
    # [cost]/[rad] the upper body solved again on the filtered legs is pulled towards its own joints with this
    # (a wrist's position task has 1 [cost]/[m]): it changes where its targets or the self-collision limit ask
    stay_cost: float = field(default=0.1)

    def __post_init__(self) -> None:
        check_fields(self)
        if not 0.0 <= self.zmp_margin <= 0.05:
            raise InputError("zmp_margin", f"must be between 0 and 0.05 m, got {self.zmp_margin}")
        if not 0.1 <= self.preview_s <= 5.0:
            raise InputError("preview_s", f"must be between 0.1 and 5 s, got {self.preview_s}")
        if not self.jerk_cost > 0.0:
            raise InputError("jerk_cost", f"must be positive, got {self.jerk_cost}")
        if not self.stay_cost >= 0.0:
            raise InputError("stay_cost", f"must be zero or positive, got {self.stay_cost}")

    @property
    def enabled(self) -> bool:
        return self.dynamics == "on"

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


__all__ = ["DynamicsConfig", "OnOff"]
