"""Keeping a floating motion on the floor.

A robot cannot hover: captured and generated human motions sometimes do (a learned prior's sample,
a clip whose floor level drifts, a person sitting on a chair the robot does not have). A jump's flight
is short, so both feet may leave the floor for at most ``IkConfig.max_flight`` seconds; over any
longer run with both ankles more than ``airborne_height`` above their standing height the whole body
is lowered until the lower foot stands, with ``flight_ramp`` seconds of smooth blending on both sides
of the run.
"""

from __future__ import annotations

import numpy as np

from harmon.geometry import smoothstep
from harmon.retarget.config import IkConfig
from harmon.retarget.footing import contact_runs


def floating_correction(elevation: np.ndarray, fps: float, config: IkConfig) -> np.ndarray:
    """(T,) [m] >= 0 to subtract from every height so that the body does not float.

    ``elevation`` (T,) [m] is the height of the lower ankle above its standing height per frame.
    Zero outside the runs longer than ``max_flight`` (and their ramps).
    """
    n = len(elevation)
    out = np.zeros(n)
    ramp = max(int(round(config.flight_ramp * fps)), 1)
    for start, end in contact_runs(elevation > config.airborne_height):
        if (end - start) / fps <= config.max_flight:
            continue
        out[start:end] = np.maximum(out[start:end], elevation[start:end])
        for edge, frames in ((start, np.arange(start - ramp, start)), (end - 1, np.arange(end, end + ramp))):
            inside = (frames >= 0) & (frames < n)
            weight = smoothstep(1.0 - np.abs(frames - edge) / (ramp + 1.0))
            depth = weight * elevation[edge]
            out[frames[inside]] = np.maximum(out[frames[inside]], depth[inside])
    return out


def summary(correction: np.ndarray, fps: float) -> dict:
    """JSON record of a correction: lowered frames, seconds and the largest drop [cm]."""
    lowered = correction > 1e-9
    return {
        "frames": int(lowered.sum()),
        "seconds": float(lowered.sum() / fps),
        "max_cm": float(100.0 * correction.max()) if len(correction) else 0.0,
    }


__all__ = ["floating_correction", "summary"]
