"""Foot contact quality: soles sliding while they touch the floor, soles below it, soles off it.

A sole is in contact while its lowest point is within ``CONTACT_HEIGHT`` of the floor; it slides
when its centre then moves horizontally faster than ``SLIDE_SPEED`` (central differences). It
penetrates when its lowest point is more than ``PENETRATION_TOLERANCE`` below z = 0. The robot is
on the floor while a sole's lowest point is within ``harmon.thresholds.GROUND_HEIGHT`` of it (as the
output contract counts it); a flight is a run of frames with neither.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from harmon.quality.sample import MotionSample
from harmon.thresholds import GROUND_HEIGHT

CONTACT_HEIGHT = 0.005  # [m]
SLIDE_SPEED = 0.3  # [m/s]
PENETRATION_TOLERANCE = 0.001  # [m]


@dataclass(frozen=True)
class FootQuality:
    contact_frames: int  # foot-frames (both feet counted) with a sole in contact
    sliding_share: float  # share of those where the sole slides
    sliding_max_speed: float  # [m/s] fastest horizontal sole speed while in contact
    penetration_share: float  # share of frames with a sole below the floor
    penetration_max_cm: float  # [cm] deepest sole corner below the floor
    flight_max_s: float  # [s] longest run of frames with both soles off the floor
    grounded_share: float  # share of frames with a sole on the floor

    def as_dict(self) -> dict:
        return asdict(self)


def sole_speed(sample: MotionSample) -> np.ndarray:
    """(T, 2) [m/s] horizontal speed of the centre of each sole."""
    centre = sample.corners.mean(axis=2)[..., :2]  # (T, 2, 2)
    if sample.num_frames < 2:
        return np.zeros((sample.num_frames, 2))
    return np.linalg.norm(np.gradient(centre, axis=0), axis=-1) * sample.fps


def foot_quality(sample: MotionSample) -> FootQuality:
    height = sample.sole_height  # (T, 2)
    contact = height < CONTACT_HEIGHT
    speed = sole_speed(sample)
    sliding = contact & (speed > SLIDE_SPEED)
    below = -height.min(axis=1)  # (T,) [m] deepest corner below the floor
    n = int(contact.sum())
    flight = sample.kinematics.longest_flight(GROUND_HEIGHT)
    return FootQuality(
        contact_frames=n,
        sliding_share=float(sliding.sum() / n) if n else 0.0,
        sliding_max_speed=float(speed[contact].max()) if n else 0.0,
        penetration_share=float(np.mean(below > PENETRATION_TOLERANCE)),
        penetration_max_cm=float(100 * max(below.max(), 0.0)),
        flight_max_s=(flight[1] - flight[0]) / sample.fps if flight else 0.0,
        grounded_share=float(np.mean(height.min(axis=1) <= GROUND_HEIGHT)),
    )


__all__ = ["CONTACT_HEIGHT", "PENETRATION_TOLERANCE", "SLIDE_SPEED", "FootQuality", "foot_quality", "sole_speed"]
