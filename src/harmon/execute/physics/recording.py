"""What the simulation records at each control tick, for the simulated motion and the report."""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from harmon.execute.physics.scene import Scene


@dataclass
class Recording:
    scene: Scene
    foot_bodies: tuple[int, int]  # MuJoCo body id of the left and right foot link
    times: list[float] = field(default_factory=list)  # [s]
    joints: list[np.ndarray] = field(default_factory=list)  # (J,) [rad] in the robot's order
    root: list[np.ndarray] = field(default_factory=list)  # (7,) position [m], quaternion wxyz
    com: list[np.ndarray] = field(default_factory=list)  # (3,) [m]
    feet: list[np.ndarray] = field(default_factory=list)  # (2, 3) [m] foot link origins
    touching: list[np.ndarray] = field(default_factory=list)  # (2,) bool: the foot touches the floor
    walking: list[bool] = field(default_factory=list)
    com_wanted: list[np.ndarray] = field(default_factory=list)  # (3,) motion's own CoM (NaN walking)
    legs_wanted: list[np.ndarray] = field(default_factory=list)  # (L,) motion's legs (NaN walking)
    torque_ratio: np.ndarray | None = None  # (A,) largest |tau| / effort so far

    def tick(
        self, data: mujoco.MjData, t: float, com: np.ndarray, walking: bool, com_wanted: np.ndarray, legs: np.ndarray
    ) -> None:
        scene = self.scene
        self.times.append(t)
        self.joints.append(data.qpos[scene.joint_qadr].copy())
        self.root.append(scene.root_pose(data))
        self.com.append(np.asarray(com, dtype=float).copy())
        self.feet.append(np.array([data.xpos[b] for b in self.foot_bodies]))
        self.touching.append(self._touching(data))
        self.walking.append(walking)
        self.com_wanted.append(np.asarray(com_wanted, dtype=float).copy())
        self.legs_wanted.append(np.asarray(legs, dtype=float).copy())

    def torques(self, tau: np.ndarray, efforts: np.ndarray) -> None:
        ratio = np.abs(tau) / np.maximum(efforts, 1e-9)
        self.torque_ratio = ratio if self.torque_ratio is None else np.maximum(self.torque_ratio, ratio)

    def _touching(self, data: mujoco.MjData) -> np.ndarray:
        model, floor = self.scene.model, self.scene.floor_geom
        pairs = data.contact.geom[: data.ncon]  # (C, 2)
        other = np.where(pairs[:, 0] == floor, pairs[:, 1], pairs[:, 0])[(pairs == floor).any(axis=1)]
        bodies = model.geom_bodyid[other]
        return np.array([np.any(bodies == foot) for foot in self.foot_bodies])

    def arrays(self) -> dict[str, np.ndarray]:
        return {
            "time": np.array(self.times),
            "joints": np.array(self.joints),
            "root": np.array(self.root),
            "com": np.array(self.com),
            "feet": np.array(self.feet),
            "touching": np.array(self.touching),
            "walking": np.array(self.walking, dtype=bool),
            "com_wanted": np.array(self.com_wanted),
            "legs_wanted": np.array(self.legs_wanted),
        }
