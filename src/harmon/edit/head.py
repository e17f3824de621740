"""Head keyframes (the head role's degrees) to smooth per-frame head joint angles.

The head role speaks in pitch (+ looks down, - up), yaw (+ looks left) and roll (+ tilts toward
the right shoulder). Which joint carries each and with which sign is found by forward kinematics
of the robot itself, not assumed: each head joint is turned a little at the zero pose and the
head frame's rotation relative to the torso gives the joint's axis. A joint about the torso's
up axis is the yaw (a positive turn about +z looks left), one about the left axis the pitch (a
positive turn about +y tips the gaze down), one about the forward axis the roll (a positive
turn about +x tips the head's top toward -y, the right shoulder). On the GR1 all three signs
come out +1 (its yaw, pitch and roll joints carry the angles of their names).

The robot spec's ``editing.head_cues`` says who answers: ``head`` (the head group), ``waist``
(a robot without a head turns its torso instead: the waist joints, found the same way from the
torso's rotation relative to the pelvis, and added to the body's own waist motion), or ``none``.
An angle no joint can carry (the GR2 and GR3 heads have no roll) is left out and named by
:attr:`HeadMapping.missing`, for the report.

Between keyframes the angles follow a monotone cubic (PCHIP: no overshoot past a keyframe),
then are held at the last keyframe, rate-limited to the joints' velocity limits and clipped to
their URDF limits.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import PchipInterpolator

from harmon.agents.schemas import HeadKeyframe
from harmon.errors import HarmonError
from harmon.robots import RobotModel

ANGLES: tuple[str, ...] = ("pitch", "yaw", "roll")
_AXIS_OF = {"roll": 0, "pitch": 1, "yaw": 2}  # torso axis each angle turns about: x, y, z
PROBE = 0.2  # [rad] turn used to find a joint's axis


@dataclass(frozen=True)
class HeadMapping:
    """Which joint carries each angle, and the sign from the role's convention to the joint."""

    joints: dict[str, str]  # angle -> joint name
    signs: dict[str, float]  # angle -> +1 / -1
    carrier: str = "head"  # "head", or "waist" for a robot that turns its torso instead

    @property
    def missing(self) -> tuple[str, ...]:
        """Angles no joint of the carrier can make."""
        return tuple(a for a in ANGLES if a not in self.joints)


@dataclass(frozen=True)
class HeadTrajectory:
    joint_names: tuple[str, ...]  # the carrier's joints (head, or waist)
    values: np.ndarray  # (T, len(joint_names)) [rad] in joint_names order
    additive: bool = False  # True: added to the body's own angles of these joints (the waist)


def _axis_in_base(robot: RobotModel, joint: str, base: str, moved: str) -> np.ndarray:
    """Unit rotation axis (frame ``base``) of a small positive turn of ``joint`` at the zero pose,
    seen in the rotation of frame ``moved`` relative to ``base``."""
    q = np.zeros((2, len(robot.joint_names)))
    q[1, robot.index(joint)] = PROBE
    conf = robot.to_q(np.zeros((2, 3)), np.tile([1.0, 0.0, 0.0, 0.0], (2, 1)), q)
    _, rot = robot.frame_placements(conf, [base, moved])
    rel0 = rot[0, 0].T @ rot[0, 1]
    rel1 = rot[1, 0].T @ rot[1, 1]
    delta = rel1 @ rel0.T  # rotation added by the probe, base frame
    axis = np.array([delta[2, 1] - delta[1, 2], delta[0, 2] - delta[2, 0], delta[1, 0] - delta[0, 1]])
    return axis / max(np.linalg.norm(axis), 1e-12)


_MAPPINGS: dict[str, HeadMapping] = {}


def _mapping(robot: RobotModel) -> HeadMapping:
    carrier = robot.spec.editing.head_cues
    keypoints = robot.spec.keypoints
    if carrier == "waist":
        joints, base, moved = robot.spec.groups["waist"], keypoints["pelvis"], keypoints["torso"]
    elif carrier == "head":
        joints, base, moved = robot.spec.groups["head"], keypoints["torso"], keypoints["head"]
    else:
        joints, base, moved = (), "", ""
    names: dict[str, str] = {}
    signs: dict[str, float] = {}
    for joint in joints:
        axis = _axis_in_base(robot, joint, base, moved)
        k = int(np.argmax(np.abs(axis)))
        if abs(axis[k]) < 0.9:
            raise HarmonError(f"{carrier} joint {joint} turns about {axis.round(2)}, not a torso axis")
        angle = {v: a for a, v in _AXIS_OF.items()}[k]
        # pitch: role + is down = a positive turn about +y; yaw: + left = about +z; roll: + right = about +x
        if angle not in names:  # the first joint about an axis carries it (the nearest the torso)
            names[angle] = joint
            signs[angle] = float(np.sign(axis[k]))
    return HeadMapping(joints=names, signs=signs, carrier=carrier)


def head_mapping(robot: RobotModel) -> HeadMapping:
    """Angle -> joint and sign for ``robot``'s head cues, found by forward kinematics (cached by the
    robot model's identity)."""
    if robot.identity not in _MAPPINGS:
        _MAPPINGS[robot.identity] = _mapping(robot)
    return _MAPPINGS[robot.identity]


def keyframe_angles(keyframes: list[HeadKeyframe]) -> tuple[np.ndarray, np.ndarray]:
    """Frames (K,) and angles (K, 3) [deg] pitch, yaw, roll, sorted and unique by frame."""
    by_frame = {k.keyframe: (k.head_pitch, k.head_yaw, k.head_roll) for k in keyframes}
    frames = np.array(sorted(by_frame), dtype=float)
    return frames, np.array([by_frame[int(f)] for f in frames], dtype=float)


def _rate_limit(values: np.ndarray, max_step: np.ndarray) -> np.ndarray:
    """(T, J): each frame moves at most ``max_step`` (J,) from the previous one."""
    out = values.copy()
    for t in range(1, len(out)):
        out[t] = out[t - 1] + np.clip(out[t] - out[t - 1], -max_step, max_step)
    return out


def head_trajectory(
    keyframes: list[HeadKeyframe], num_frames: int, fps: float, robot: RobotModel
) -> HeadTrajectory | None:
    """Per-frame angles of the carrier's joints through the keyframes (role convention, degrees);
    None when the robot cannot answer head cues at all."""
    mapping = head_mapping(robot)
    if not mapping.joints:
        return None
    frames, angles = keyframe_angles(keyframes)
    t = np.arange(num_frames, dtype=float)
    if len(frames) == 1:
        degrees = np.tile(angles[0], (num_frames, 1))
    else:
        degrees = PchipInterpolator(frames, angles, axis=0, extrapolate=False)(t)
        degrees[t < frames[0]] = angles[0]
        degrees[t > frames[-1]] = angles[-1]
    names = tuple(dict.fromkeys(mapping.joints[a] for a in ANGLES if a in mapping.joints))
    values = np.zeros((num_frames, len(names)))
    for a, angle in enumerate(ANGLES):
        if angle in mapping.joints:
            col = names.index(mapping.joints[angle])
            values[:, col] = mapping.signs[angle] * np.radians(degrees[:, a])
    idx = robot.indices(names)
    additive = mapping.carrier == "waist"
    # an added motion leaves half the speed to the body's own waist motion
    share = 0.5 if additive else 0.95
    values = _rate_limit(values, robot.velocity[idx] / fps * share)
    values = np.clip(values, robot.lower[idx], robot.upper[idx])
    return HeadTrajectory(joint_names=names, values=values, additive=additive)
