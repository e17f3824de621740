"""The evaluation signals of ``shared/eval/README.md``: named time series over a robot motion.

``Signals(motion)[name]`` computes a signal on first use and caches it; forward kinematics runs
once per motion for every keypoint. Names:

- ``pos.K.x|y|z`` [m] keypoint K in the body frame (origin the pelvis on the floor, x its heading,
  y left, z up from the floor)
- ``root.x|y`` [m] pelvis displacement since frame 0 in the initial heading frame; ``root.z`` [m]
  pelvis height; ``root.yaw`` [deg] heading change since frame 0, unwrapped, + left
- ``head.yaw|pitch|roll`` [deg] head relative to torso: + looking left / up / tilting toward the
  right shoulder (gaze azimuth, gaze elevation, rotation about the gaze)
- ``torso.pitch`` [deg] lean of the torso's up axis from vertical toward the torso's front, + forward
- ``dist.K1.K2`` [m] distance between two keypoints
- ``curl.S_F`` [0..1] the finger's first joint in the robot spec (its proximal joint; the thumb's
  pitch joint) over its curl range in the closing direction (on the Fourier hands: the joint angle
  over its limit farther from zero); 0 for a finger the robot's hand does not have
- ``time`` [s] since frame 0
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from harmon.errors import UnknownNameError
from harmon.geometry import rot_z
from harmon.kinematics import MotionKinematics
from harmon.robots import RobotModel
from harmon.types import RobotMotion

AXES = {"x": 0, "y": 1, "z": 2}
SIDES = ("left", "right")
FINGERS = ("thumb", "index", "middle", "ring", "pinky")
ROOT = ("x", "y", "z", "yaw")
HEAD = ("yaw", "pitch", "roll")


class UnknownSignalError(UnknownNameError):
    """A predicate names a signal that does not exist; the message gives the signal grammar."""

    def __init__(self, name: str, keypoints: tuple[str, ...]) -> None:
        super().__init__("signal", name, signal_names(keypoints))
        grammar = (
            "pos.K.x|y|z, root.x|y|z|yaw, head.yaw|pitch|roll, torso.pitch, dist.K1.K2, "
            f"curl.left|right_{'|'.join(FINGERS)}, time; K: {', '.join(keypoints)}"
        )
        self.args = (f"unknown signal {name!r}; valid: {grammar}",)


def signal_names(keypoints: tuple[str, ...]) -> list[str]:
    """Every valid signal name for a robot with these keypoints."""
    names = [f"pos.{k}.{a}" for k in keypoints for a in AXES]
    names += [f"root.{r}" for r in ROOT] + [f"head.{h}" for h in HEAD] + ["torso.pitch", "time"]
    names += [f"dist.{a}.{b}" for a in keypoints for b in keypoints if a != b]
    names += [f"curl.{s}_{f}" for s in SIDES for f in FINGERS]
    return names


def check_signal_name(name: str, keypoints: tuple[str, ...]) -> None:
    """Raise ``UnknownSignalError`` unless ``name`` is a valid signal."""
    parts = name.split(".") if isinstance(name, str) else []
    head, rest = (parts[0], parts[1:]) if parts else ("", [])
    ok = {
        "pos": len(rest) == 2 and rest[0] in keypoints and rest[1] in AXES,
        "root": len(rest) == 1 and rest[0] in ROOT,
        "head": len(rest) == 1 and rest[0] in HEAD,
        "torso": rest == ["pitch"],
        "dist": len(rest) == 2 and rest[0] in keypoints and rest[1] in keypoints and rest[0] != rest[1],
        "curl": len(rest) == 1 and _split_finger(rest[0]) is not None,
        "time": rest == [],
    }.get(head, False)
    if not ok:
        raise UnknownSignalError(str(name), keypoints)


def signal_unit(name: str) -> str:
    """Unit of a signal: "m", "deg", "s" or "" (curl)."""
    group, _, rest = name.partition(".")
    if group in ("head", "torso") or rest == "yaw":
        return "deg"
    return {"curl": "", "time": "s"}.get(group, "m")


def _split_finger(word: str) -> tuple[str, str] | None:
    side, _, finger = word.partition("_")
    return (side, finger) if side in SIDES and finger in FINGERS else None


class SignalSource(Protocol):
    """What predicates read: named (T,) series sampled at ``fps``."""

    @property
    def fps(self) -> float: ...

    def __getitem__(self, name: str) -> np.ndarray: ...


@dataclass(frozen=True)
class ArraySignals:
    """Signals given as arrays, e.g. measured elsewhere or synthesised to check a predicate."""

    values: dict[str, np.ndarray]  # name -> (T,)
    fps: float  # [Hz]

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.values:
            raise UnknownNameError("signal", name, self.values)
        return np.asarray(self.values[name], dtype=np.float64)


class Signals:
    """Lazily computed, cached signals of one robot motion."""

    def __init__(self, motion: RobotMotion, robot: RobotModel, kinematics: MotionKinematics | None = None) -> None:
        self.kin = kinematics or MotionKinematics.of(motion, robot)
        self.motion = motion
        self.robot = robot
        self.keypoints = self.kin.keypoints
        self._cache: dict[str, np.ndarray] = {}

    @property
    def fps(self) -> float:
        return self.motion.fps

    @property
    def num_frames(self) -> int:
        return self.motion.num_frames

    def __getitem__(self, name: str) -> np.ndarray:
        """(T,) values of signal ``name``; raises ``UnknownSignalError`` for an invalid name."""
        if name not in self._cache:
            check_signal_name(name, self.keypoints)
            group, _, rest = name.partition(".")
            compute: Callable[[str], np.ndarray] = getattr(self, f"_{group}")
            self._cache[name] = np.asarray(compute(rest), dtype=np.float64)
        return self._cache[name]

    # ---- families ------------------------------------------------------------------------
    def _pos(self, rest: str) -> np.ndarray:
        keypoint, axis = rest.split(".")
        return self.kin.body_pos[:, self.kin.index(keypoint), AXES[axis]]

    def _root(self, rest: str) -> np.ndarray:
        pelvis = self.kin.position("pelvis")
        if rest == "z":
            return pelvis[:, 2]
        yaw = self.kin.pelvis_yaw
        if rest == "yaw":
            return np.degrees(yaw - yaw[0])
        disp = (rot_z(-yaw[0]) @ (pelvis - pelvis[0]).T).T  # (T, 3) in the initial heading frame
        return disp[:, AXES[rest]]

    def _head(self, rest: str) -> np.ndarray:
        rel = self.kin.rotation("torso").transpose(0, 2, 1) @ self.kin.rotation("head")  # (T, 3, 3)
        if rest == "yaw":
            angle = np.arctan2(rel[:, 1, 0], rel[:, 0, 0])
        elif rest == "pitch":  # elevation of the gaze (head x axis) above the torso's horizontal
            angle = np.arcsin(np.clip(rel[:, 2, 0], -1.0, 1.0))
        else:  # rotation about the gaze; the head's up axis tipping to -y is toward the right shoulder
            angle = np.arctan2(rel[:, 2, 1], rel[:, 2, 2])
        return np.degrees(angle)

    def _torso(self, rest: str) -> np.ndarray:
        rot = self.kin.rotation("torso")
        up = rot[:, :, 2]  # (T, 3) torso up axis in the world
        left = rot[:, :2, 1]  # (T, 2) torso left axis on the floor: stays level while leaning
        forward = np.stack([left[:, 1], -left[:, 0]], axis=1)
        forward /= np.maximum(np.linalg.norm(forward, axis=1, keepdims=True), 1e-9)
        along = np.sum(up[:, :2] * forward, axis=1)
        return np.degrees(np.arctan2(along, up[:, 2]))

    def _dist(self, rest: str) -> np.ndarray:
        a, b = rest.split(".")
        return np.linalg.norm(self.kin.position(a) - self.kin.position(b), axis=1)

    def _curl(self, rest: str) -> np.ndarray:
        side, finger = _split_finger(rest)  # type: ignore[misc]  # validated by check_signal_name
        joints = self.robot.spec.finger(side, finger)
        if not joints:  # the robot's hand has no such finger: it never bends
            return np.zeros(self.num_frames)
        first = joints[0]  # the proximal joint: its signed angle over its curl range
        return first.fraction(self.motion.column(first.joint)) + 0.0  # + 0.0 turns -0.0 into 0.0

    def _time(self, rest: str) -> np.ndarray:
        return np.arange(self.num_frames) / self.fps
