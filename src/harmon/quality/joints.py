"""Joint-space quality: margins to the URDF position and velocity limits, and acceleration spikes.

Velocities and accelerations are finite differences at the motion's frame rate. A spike is a frame
where some joint's speed changes by more than ``SPIKE_SHARE`` of its URDF velocity limit from one
frame to the next: a jolt no controller follows, whatever the frame rate. The largest acceleration
is also given against the execution stage's per-joint limits (``harmon.execute.safety``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from harmon.execute.safety import robot_limits
from harmon.quality.sample import MotionSample

SPIKE_SHARE = 0.5  # [-] a change of speed over this share of the velocity limit in one frame is a spike
TOLERANCE = 1e-6  # [rad] slack on position limits


@dataclass(frozen=True)
class JointQuality:
    position_margin_deg: float  # [deg] closest approach of a body joint to a position limit (negative: outside)
    position_violations: int  # (frame, joint) samples outside the limits
    velocity_ratio_max: float  # [-] fastest joint speed over its URDF limit
    velocity_violations: int  # (frame, joint) samples faster than the limit (1 ‰ slack)
    acceleration_spike_share: float  # share of frames with an acceleration spike
    acceleration_ratio_max: float  # [-] largest acceleration over the execution stage's limit
    worst_joint: str  # the joint with the largest change of speed in one frame, over its velocity limit

    def as_dict(self) -> dict:
        return asdict(self)


def joint_quality(sample: MotionSample) -> JointQuality:
    robot = sample.robot
    names = robot.actuated_names
    cols = robot.indices(names)
    q = robot.reorder(sample.motion)[:, cols]  # (T, J) [rad]
    limits = robot_limits(robot)
    lower, upper = robot.lower[cols], robot.upper[cols]
    margin = np.minimum(q - lower, upper - q)
    body = set(robot.spec.body_joints)
    body_cols = [k for k, n in enumerate(names) if n in body]  # fingers rest on a limit by design
    vel = np.abs(np.diff(q, axis=0)) * sample.fps if len(q) > 1 else np.zeros((0, len(cols)))
    ratio = vel / robot.velocity[cols]
    dv = np.abs(np.diff(q, n=2, axis=0)) * sample.fps if len(q) > 2 else np.zeros((0, len(cols)))  # [rad/s]
    jolt = dv / robot.velocity[cols]  # (T - 2, J) change of speed in one frame over the velocity limit
    acc_ratio = dv * sample.fps / limits.acceleration[cols]
    worst = int(np.argmax(jolt.max(axis=0))) if len(jolt) else 0
    return JointQuality(
        position_margin_deg=float(np.degrees(margin[:, body_cols].min())),
        position_violations=int(np.sum(margin < -TOLERANCE)),
        velocity_ratio_max=float(ratio.max()) if len(ratio) else 0.0,
        velocity_violations=int(np.sum(ratio > 1.001)),
        acceleration_spike_share=float(np.mean(np.any(jolt > SPIKE_SHARE, axis=1))) if len(jolt) else 0.0,
        acceleration_ratio_max=float(acc_ratio.max()) if len(acc_ratio) else 0.0,
        worst_joint=names[worst],
    )


__all__ = ["SPIKE_SHARE", "JointQuality", "joint_quality"]
