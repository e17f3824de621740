"""The output contract every robot motion must meet (``shared/eval/README.md``).

``check_contract(motion, robot)`` returns every violation with the data to find it. The rules:

- ``joint_names``: the motion has exactly the robot's movable joints
- ``finite``: no NaN or infinite value; ``unit_quaternion``: |root_quat| = 1 within 1e-6
- ``joint_limits``: every joint inside its URDF limits within 1e-6 rad
- ``joint_speed``: finite-difference speed at ``fps`` within the URDF velocity limit (the robot
  model substitutes its documented default where the URDF gives 0)
- ``mimic``: mimic joints follow ``multiplier * source + offset`` within 1e-6 rad
- ``sole_below_floor``: no sole point more than 2 cm below the floor
- ``floating``: the lowest sole is on the floor (within 3 cm) on at least half of the frames and
  never leaves it for more than 0.5 s (a jump's flight is shorter)
- ``initial_pose``: at frame 0 the pelvis is at x = y = 0 within 1 cm, facing +x within 2 degrees

The numbers of ``sole_below_floor`` and ``floating`` are rows of the threshold table
(``harmon.thresholds``: ``feet.penetration_max_cm``, ``feet.flight_max_s``, ``feet.grounded_share``,
``GROUND_HEIGHT``), the ones ``harmon check`` applies.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from harmon.geometry import matrix_heading
from harmon.kinematics import MotionKinematics
from harmon.robots import RobotModel
from harmon.thresholds import GROUND_HEIGHT, threshold
from harmon.types import RobotMotion

LIMIT_TOL = 1e-6  # [rad]
SPEED_TOL = 1e-6  # [rad/s]
MIMIC_TOL = 1e-6  # [rad]
QUAT_TOL = 1e-6
MAX_PENETRATION = threshold("feet.penetration_max_cm").value / 100  # [m] deepest sole point below the floor
MAX_FLIGHT = threshold("feet.flight_max_s").value  # [s] longest time with both soles off the floor
MIN_GROUNDED_SHARE = threshold("feet.grounded_share").value  # of frames with a sole on the floor
START_POS_TOL = 0.01  # [m]
START_YAW_TOL = 2.0  # [deg]


@dataclass(frozen=True)
class Violation:
    check: str  # rule name, e.g. "joint_limits"
    message: str  # one line for people
    data: dict[str, Any] = field(default_factory=dict)  # the numbers behind it

    def to_dict(self) -> dict[str, Any]:
        return {"check": self.check, "message": self.message, "data": self.data}


@dataclass(frozen=True)
class ContractResult:
    violations: tuple[Violation, ...]

    @property
    def passed(self) -> bool:
        return not self.violations

    def checks_failed(self) -> list[str]:
        return sorted({v.check for v in self.violations})

    def summary(self) -> str:
        return (
            "ok"
            if self.passed
            else "; ".join(v.message for v in self.violations[:3])
            + (f" (+{len(self.violations) - 3} more)" if len(self.violations) > 3 else "")
        )

    def to_dict(self) -> dict[str, Any]:
        return {"passed": self.passed, "violations": [v.to_dict() for v in self.violations]}


def check_contract(
    motion: RobotMotion, robot: RobotModel, kinematics: MotionKinematics | None = None
) -> ContractResult:
    """Every contract violation of ``motion`` on ``robot`` (none: it meets the contract)."""
    found: list[Violation] = []
    missing = sorted(set(robot.joint_names) - set(motion.joint_names))
    extra = sorted(set(motion.joint_names) - set(robot.joint_names))
    if missing or extra:
        found.append(
            Violation(
                "joint_names",
                f"joints missing {missing[:5]} / unknown {extra[:5]}",
                {"missing": missing, "unknown": extra},
            )
        )
        return ContractResult(tuple(found))
    found += _finite(motion)
    if found:
        return ContractResult(tuple(found))
    joints = robot.reorder(motion)  # (T, J) [rad] in the robot's order
    found += _unit_quaternions(motion)
    found += _limits(robot, joints)
    found += _speeds(robot, joints, motion.fps)
    found += _mimic(robot, joints)
    kin = kinematics or MotionKinematics.of(motion, robot)
    found += _below_floor(kin.sole_height, motion.fps)
    found += _floating(kin)
    found += _initial_pose(motion)
    return ContractResult(tuple(found))


def _finite(motion: RobotMotion) -> list[Violation]:
    out = []
    for name in ("joint_pos", "root_pos", "root_quat"):
        bad = ~np.isfinite(getattr(motion, name))
        if bad.any():
            frame = int(np.argwhere(bad)[0][0])
            out.append(
                Violation(
                    "finite",
                    f"{name} has {int(bad.sum())} non-finite values (first at frame {frame})",
                    {"array": name, "count": int(bad.sum()), "first_frame": frame},
                )
            )
    return out


def _unit_quaternions(motion: RobotMotion) -> list[Violation]:
    err = np.abs(np.linalg.norm(motion.root_quat, axis=1) - 1.0)
    if err.max() <= QUAT_TOL:
        return []
    frame = int(err.argmax())
    return [
        Violation(
            "unit_quaternion",
            f"root_quat norm off by {err[frame]:.2g} at frame {frame}",
            {"frame": frame, "norm_error": float(err[frame])},
        )
    ]


def _limits(robot: RobotModel, joints: np.ndarray) -> list[Violation]:
    over = np.maximum(joints - robot.upper, robot.lower - joints)  # (T, J) [rad] > 0 outside
    out = []
    for j in np.flatnonzero(over.max(axis=0) > LIMIT_TOL):
        t = int(over[:, j].argmax())
        name, value = robot.joint_names[j], float(joints[t, j])
        lo, hi = float(robot.lower[j]), float(robot.upper[j])
        out.append(
            Violation(
                "joint_limits",
                f"{name} = {value:.3f} rad outside [{lo:.3f}, {hi:.3f}] at frame {t}",
                {"joint": name, "frame": t, "value": value, "lower": lo, "upper": hi},
            )
        )
    return out


def _speeds(robot: RobotModel, joints: np.ndarray, fps: float) -> list[Violation]:
    if len(joints) < 2:
        return []
    speed = np.abs(np.diff(joints, axis=0)) * fps  # (T-1, J) [rad/s]
    out = []
    for j in np.flatnonzero((speed - robot.velocity).max(axis=0) > SPEED_TOL):
        t = int(speed[:, j].argmax())
        name, limit = robot.joint_names[j], float(robot.velocity[j])
        out.append(
            Violation(
                "joint_speed",
                f"{name} moves {speed[t, j]:.2f} rad/s > {limit:.2f} at frame {t}",
                {"joint": name, "frame": t, "speed": float(speed[t, j]), "limit": limit},
            )
        )
    return out


def _mimic(robot: RobotModel, joints: np.ndarray) -> list[Violation]:
    out = []
    for rule in robot.mimic:
        expected = rule.multiplier * joints[:, robot.index(rule.source)] + rule.offset
        err = np.abs(joints[:, robot.index(rule.joint)] - expected)
        if err.max() > MIMIC_TOL:
            t = int(err.argmax())
            out.append(
                Violation(
                    "mimic",
                    f"{rule.joint} off its rule by {err[t]:.3g} rad at frame {t}",
                    {"joint": rule.joint, "source": rule.source, "frame": t, "error": float(err[t])},
                )
            )
    return out


def _below_floor(soles: np.ndarray, fps: float) -> list[Violation]:
    out = []
    for side, name in enumerate(("left", "right")):
        t = int(soles[:, side].argmin())
        depth = -float(soles[t, side])
        if depth > MAX_PENETRATION:
            out.append(
                Violation(
                    "sole_below_floor",
                    f"{name} sole {depth * 100:.1f} cm below the floor at {t / fps:.2f} s",
                    {"foot": name, "frame": t, "depth_m": depth},
                )
            )
    return out


def _floating(kin: MotionKinematics) -> list[Violation]:
    lowest = kin.sole_height.min(axis=1)  # (T,) [m]
    grounded = lowest <= GROUND_HEIGHT
    fps = kin.fps
    out = []
    share = float(grounded.mean())
    if share < MIN_GROUNDED_SHARE:
        out.append(
            Violation(
                "floating",
                f"a sole touches the floor on only {share:.0%} of frames",
                {"grounded_share": share, "lowest_sole_m": float(lowest.min())},
            )
        )
    flight = kin.longest_flight(GROUND_HEIGHT)
    if flight:
        a, b = flight
        seconds = (b - a) / fps
        if seconds > MAX_FLIGHT:
            out.append(
                Violation(
                    "floating",
                    f"both soles off the floor for {seconds:.2f} s from {a / fps:.2f} s "
                    f"(lowest {lowest[a:b].min() * 100:.1f} cm up)",
                    {"start_s": a / fps, "seconds": seconds, "lowest_sole_m": float(lowest[a:b].min())},
                )
            )
    return out


def _initial_pose(motion: RobotMotion) -> list[Violation]:
    x, y = (float(v) for v in motion.root_pos[0, :2])
    w, qx, qy, qz = motion.root_quat[0]
    rot = np.array(
        [[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * w)], [2 * (qx * qy + qz * w), 1 - 2 * (qx * qx + qz * qz)]]
    )
    yaw = float(np.degrees(matrix_heading(rot)))
    out = []
    if max(abs(x), abs(y)) > START_POS_TOL:
        out.append(
            Violation(
                "initial_pose", f"pelvis starts at x = {x:.3f}, y = {y:.3f} m, not at the origin", {"x": x, "y": y}
            )
        )
    if abs(yaw) > START_YAW_TOL:
        out.append(Violation("initial_pose", f"pelvis starts facing {yaw:.1f} deg, not +x", {"yaw_deg": yaw}))
    return out
