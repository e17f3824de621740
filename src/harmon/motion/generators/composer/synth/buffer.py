"""The synthesiser's working state: one array per body channel, written by the action families."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from harmon.motion.generators.composer.body import Body
from harmon.motion.generators.composer.synth.arm_poses import rest_arm
from harmon.motion.generators.composer.synth.feet import FootPlan
from harmon.motion.generators.composer.synth.timing import slerp

LEFT, RIGHT = 0, 1


def sides_of(side: str | None, default: str = "right") -> tuple[int, ...]:
    """Limb indices (0 left, 1 right) named by a plan side."""
    side = side or default
    if side == "both":
        return (LEFT, RIGHT)
    return (LEFT,) if side == "left" else (RIGHT,)


@dataclass
class PoseBuffer:
    """Per-frame channels. Angles are (roll, pitch, yaw) [rad]; + pitch bends forward."""

    body: Body
    fps: float  # [Hz]
    t: np.ndarray  # (T,) [s]
    root_xy: np.ndarray  # (T, 2) [m] world ground point under the body's centre
    root_yaw: np.ndarray  # (T,) [rad] heading
    pelvis_dz: np.ndarray  # (T,) [m] pelvis height change from standing
    pelvis_shift: np.ndarray  # (T, 2) [m] pelvis offset from the root in the heading frame (x fwd, y left)
    pelvis_ang: np.ndarray  # (T, 3) [rad] pelvis orientation relative to the heading
    spine: np.ndarray  # (T, 3) [rad] trunk bend above the pelvis
    neck: np.ndarray  # (T, 3) [rad] head relative to the chest
    collar: np.ndarray  # (2, T) [rad] shoulder elevation
    arm_upper: np.ndarray  # (2, T, 3) upper-arm directions, chest frame
    arm_lower: np.ndarray  # (2, T, 3) forearm directions, chest frame
    arm_hang: np.ndarray  # (2, T) weight of letting the arm hang with gravity
    feet: list[FootPlan] = field(default_factory=list)

    @classmethod
    def rest(cls, body: Body, n_frames: int, fps: float) -> PoseBuffer:
        n = max(int(n_frames), 1)
        upper = np.zeros((2, n, 3))
        lower = np.zeros((2, n, 3))
        for side in (LEFT, RIGHT):
            u, f = rest_arm(side)
            upper[side] = u
            lower[side] = f
        feet = [FootPlan(side=s, home=body.foot_home(s)) for s in (LEFT, RIGHT)]
        return cls(
            body=body,
            fps=float(fps),
            t=np.arange(n) / float(fps),
            root_xy=np.zeros((n, 2)),
            root_yaw=np.zeros(n),
            pelvis_dz=np.zeros(n),
            pelvis_shift=np.zeros((n, 2)),
            pelvis_ang=np.zeros((n, 3)),
            spine=np.zeros((n, 3)),
            neck=np.zeros((n, 3)),
            collar=np.zeros((2, n)),
            arm_upper=upper,
            arm_lower=lower,
            arm_hang=np.zeros((2, n)),
            feet=feet,
        )

    @property
    def n(self) -> int:
        return int(self.t.shape[0])

    def frame(self, time: float) -> int:
        """Index of the frame at ``time`` [s] (clipped to the motion)."""
        return int(np.clip(round(time * self.fps), 0, self.n - 1))

    def root_at(self, time: float) -> tuple[np.ndarray, float]:
        i = self.frame(time)
        return self.root_xy[i].copy(), float(self.root_yaw[i])

    def heading_to_world(self, time: float, local: np.ndarray) -> np.ndarray:
        """(3,) world point of a heading-frame point (x fwd, y left, z up) relative to the root at ``time``."""
        xy, yaw = self.root_at(time)
        c, s = np.cos(yaw), np.sin(yaw)
        local = np.asarray(local, dtype=np.float64)
        return np.array([xy[0] + c * local[0] - s * local[1], xy[1] + s * local[0] + c * local[1], local[2]])

    def blend_arm(self, side: int, weight: np.ndarray, upper: np.ndarray, lower: np.ndarray) -> None:
        """Move one arm toward directions ``upper``/``lower`` ((3,) or (T, 3)) by ``weight`` (T,) in [0, 1]."""
        self.arm_upper[side] = slerp(self.arm_upper[side], upper, weight)
        self.arm_lower[side] = slerp(self.arm_lower[side], lower, weight)

    def add_trunk(self, weight: np.ndarray, pitch: float = 0.0, roll: float = 0.0, yaw: float = 0.0) -> None:
        """Bend the trunk above the pelvis by angles [deg] scaled by ``weight`` (T,)."""
        self.spine += weight[:, None] * np.deg2rad([roll, pitch, yaw])[None]

    def add_pelvis(
        self,
        weight: np.ndarray,
        dz: float = 0.0,
        dx: float = 0.0,
        dy: float = 0.0,
        pitch: float = 0.0,
        roll: float = 0.0,
        yaw: float = 0.0,
    ) -> None:
        """Move the pelvis by ``dz``/``dx``/``dy`` [m] (heading frame) and tilt it [deg], scaled by ``weight``."""
        self.pelvis_dz += weight * dz
        self.pelvis_shift += weight[:, None] * np.array([dx, dy])[None]
        self.pelvis_ang += weight[:, None] * np.deg2rad([roll, pitch, yaw])[None]
