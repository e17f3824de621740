"""Fall detection: the robot is down when any of

- ``pelvis height``: the root link is lower than ``fall_height_ratio`` of its height at the start;
- ``torso tilt``: the torso's up axis is tilted more than ``fall_tilt_deg`` from vertical, and more
  than ``TILT_BEYOND_MOTION`` beyond what the motion itself asks then (a deep bow or a reach to the
  floor tilts the torso past 45 degrees on purpose);
- ``body on the floor``: a body other than the feet touches the floor (named in the reason).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.physics.scene import Scene


@dataclass(frozen=True)
class Fall:
    time: float  # [s] execution time
    reason: str  # "pelvis height", "torso tilt" or "body on the floor"
    detail: str  # e.g. "left_knee_link touched the floor", "tilted 52 deg"

    def as_dict(self) -> dict:
        return {"time_s": round(self.time, 3), "reason": self.reason, "detail": self.detail}


TILT_BEYOND_MOTION = np.deg2rad(20.0)  # [rad]


class FallDetector:
    def __init__(
        self,
        scene: Scene,
        torso_body: str,
        start_height: float,
        motion_tilt: np.ndarray,
        rate: float,
        config: PhysicsConfig,
    ) -> None:
        """``motion_tilt``: (N,) [rad] the motion's own torso tilt at each control tick (``rate`` [Hz])."""
        self.scene = scene
        self.torso = mujoco.mj_name2id(scene.model, mujoco.mjtObj.mjOBJ_BODY, torso_body)
        self.min_height = config.fall_height_ratio * start_height
        self.max_tilt = np.maximum(np.deg2rad(config.fall_tilt_deg), np.asarray(motion_tilt) + TILT_BEYOND_MOTION)
        self.rate = rate

    def check(self, data: mujoco.MjData, t: float) -> Fall | None:
        height = float(data.qpos[self.scene.root_qadr + 2])
        if height < self.min_height:
            return Fall(t, "pelvis height", f"pelvis at {height:.2f} m, below {self.min_height:.2f} m")
        up_z = float(data.xmat[self.torso][8])  # world z of the torso's z axis
        tilt = float(np.arccos(np.clip(up_z, -1.0, 1.0)))
        if tilt > self.max_tilt[min(int(round(t * self.rate)), len(self.max_tilt) - 1)]:
            return Fall(t, "torso tilt", f"torso tilted {np.rad2deg(tilt):.0f} deg")
        model, floor = self.scene.model, self.scene.floor_geom
        pairs = data.contact.geom[: data.ncon]  # (C, 2)
        other = np.where(pairs[:, 0] == floor, pairs[:, 1], pairs[:, 0])[(pairs == floor).any(axis=1)]
        for body in model.geom_bodyid[other]:
            if int(body) not in self.scene.foot_bodies:
                name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, int(body))
                return Fall(t, "body on the floor", f"{name} touched the floor")
        return None
