"""Dynamic consistency: the push from outside a motion needs beyond what its feet can supply.

Per frame (``harmon.dynamics``): velocities and accelerations of the configuration path
(Savitzky-Golay over 0.2 s, ``derivatives``), the wrench the world must apply to the floating base
(RNEA, ``wrench``), the soles in contact (height and speed with hysteresis, ``contacts``) and the
contact forces in their friction cones that come closest to that wrench. What remains is the
*external force*, as a share of body weight (a torque counts as the force at the standing CoM
height that makes it up). Besides: the share of contact frames whose ZMP (of the required wrench)
lies more than ``ZMP_TOLERANCE`` outside the support polygon of the loaded sole corners; flight
frames (no sole in contact) and how far the centre of mass departs from a ballistic arc fitted to
each flight with its take-off and landing frames; and, over single-support frames, the share with
the centre of mass above the stance sole.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from harmon.dynamics.contacts import detect_contacts, loaded_corners, runs
from harmon.dynamics.derivatives import velocities
from harmon.dynamics.standing import GRAVITY, body_weight, standing_com_height
from harmon.dynamics.support import hull, inside, signed_margin
from harmon.dynamics.wrench import required_wrenches, residual, residual_force, zmp
from harmon.quality.feet import sole_speed
from harmon.quality.sample import MotionSample

ZMP_TOLERANCE = 0.005  # [m] a ZMP this far outside the support polygon still counts as inside
LOW_FORCE = 0.05  # [-] share of body weight: above this, a frame needs a noticeable push
HIGH_FORCE = 0.20  # [-] share of body weight: above this, a push no controller hides


@dataclass(frozen=True)
class DynamicsQuality:
    external_force_mean_pct: float  # [% of body weight] mean over frames of the unsupplied wrench
    external_force_p95_pct: float  # [% of body weight]
    external_force_over_5pct_share: float  # share of frames needing more than 5 % of body weight
    external_force_over_20pct_share: float  # share of frames needing more than 20 % of body weight
    contact_frames: int  # frames with a sole in contact
    zmp_outside_share: float  # share of contact frames with the ZMP outside the support polygon
    flight_frames: int  # frames with no sole in contact
    flight_ballistic_error_cm: float  # [cm] largest distance of the CoM from its flight's ballistic arc
    single_support_frames: int  # frames with exactly one sole in contact
    com_over_stance_share: float  # share of those with the CoM above the stance sole

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class FrameDynamics:
    """Per-frame quantities behind ``DynamicsQuality``."""

    com: np.ndarray  # (T, 3) [m]
    contact: np.ndarray  # (T, 2) bool left, right sole in contact
    external: np.ndarray  # (T,) [-] unsupplied force over body weight
    zmp: np.ndarray  # (T, 2) [m] NaN where the motion does not push on the floor
    zmp_margin: np.ndarray  # (T,) [m] signed distance inside the support polygon (NaN without contact)


def frame_dynamics(sample: MotionSample) -> FrameDynamics:
    robot = sample.robot
    v, a = velocities(robot.model, sample.q, sample.fps)
    wrench, com = required_wrenches(robot.model, sample.q, v, a)
    contact = detect_contacts(sample.sole_height, sole_speed(sample))
    loaded = loaded_corners(sample.corners, contact)  # (T, 2, 4)
    length = standing_com_height(robot)
    res = np.empty_like(wrench)
    margins = np.full(sample.num_frames, np.nan)
    points = zmp(wrench, com)
    for t in range(sample.num_frames):
        pts = sample.corners[t][loaded[t]]  # (N, 3)
        res[t] = residual(wrench[t], pts, com[t], length)
        if len(pts):
            margins[t] = -np.inf if np.isnan(points[t, 0]) else signed_margin(points[t], hull(pts[:, :2]))
    external = residual_force(res, length) / body_weight(robot)
    return FrameDynamics(com, contact, external, points, margins)


def ballistic_error(com: np.ndarray, fps: float, flight: np.ndarray) -> float:
    """[m] largest distance of ``com`` (T, 3) from the ballistic arc fitted (least squares on
    position and velocity, gravity fixed) to each run of ``flight`` (T,) with its boundary frames."""
    worst = 0.0
    gravity = np.array([0.0, 0.0, -GRAVITY])
    for start, end in runs(flight):
        lo, hi = max(start - 1, 0), min(end, len(com) - 1)  # take-off and landing frames
        if hi - lo < 2:
            continue  # two points always lie on an arc
        t = (np.arange(lo, hi + 1) - lo) / fps
        free = com[lo : hi + 1] - 0.5 * np.outer(t * t, gravity)
        design = np.column_stack([np.ones_like(t), t])
        coef, *_ = np.linalg.lstsq(design, free, rcond=None)
        worst = max(worst, float(np.linalg.norm(free - design @ coef, axis=1).max()))
    return worst


def com_over_stance(sample: MotionSample, com: np.ndarray, contact: np.ndarray) -> tuple[int, float]:
    """Single-support frames and the share of them with the CoM (T, 3) over the stance sole."""
    single = np.flatnonzero(contact.sum(axis=1) == 1)
    over = [inside(com[t, :2], hull(sample.corners[t, int(np.argmax(contact[t])), :, :2])) for t in single]
    return len(single), float(np.mean(over)) if over else 1.0


def dynamics_quality(sample: MotionSample) -> DynamicsQuality:
    frames = frame_dynamics(sample)
    ext = 100.0 * frames.external
    touching = frames.contact.any(axis=1)
    margins = frames.zmp_margin[touching]
    flight = np.asarray(~touching, dtype=bool)
    single, over = com_over_stance(sample, frames.com, frames.contact)
    return DynamicsQuality(
        external_force_mean_pct=float(ext.mean()),
        external_force_p95_pct=float(np.percentile(ext, 95)),
        external_force_over_5pct_share=float(np.mean(frames.external > LOW_FORCE)),
        external_force_over_20pct_share=float(np.mean(frames.external > HIGH_FORCE)),
        contact_frames=int(touching.sum()),
        zmp_outside_share=float(np.mean(margins < -ZMP_TOLERANCE)) if len(margins) else 0.0,
        flight_frames=int(flight.sum()),
        flight_ballistic_error_cm=100.0 * ballistic_error(frames.com, sample.fps, flight),
        single_support_frames=single,
        com_over_stance_share=over,
    )


__all__ = ["ZMP_TOLERANCE", "DynamicsQuality", "FrameDynamics", "dynamics_quality", "frame_dynamics"]
