"""A saved motion and the robot it was made for: what a command reading a motion folder opens first.

``open_motion(path)`` reads ``motion.npz`` and resolves its robot once:

1. the robot the user gave (``--robot``: a built-in name or a spec file), else
2. the spec file the motion records (``motion.npz``'s ``robot_spec``; for folders written before
   motions carried it, ``report.json``'s ``robot_spec``), else
3. the built-in robot of the motion's name.

The robot must carry the motion's name and its movable joints, else the motion is refused (one
line). When the robot's content hash (``RobotModel.identity``: URDF and spec) differs from the one
the motion records, the spec or URDF changed since the motion was made: one warning line, and the
motion is used with the robot as it is now (a corrected frame or limit is what a user wants
applied; a joint renamed or removed is refused by the joint check).
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass
from pathlib import Path

from harmon.errors import InputError
from harmon.io.motion_file import RobotRecord, load_robot_motion, read_robot_record, resolve_motion_path
from harmon.robots.model import RobotModel, load_robot
from harmon.robots.registry import UnknownRobotError, available
from harmon.robots.spec import SpecError
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

REPORT_FILE = "report.json"


@dataclass(frozen=True)
class SavedMotion:
    """A motion read from disk with its resolved robot."""

    path: Path  # the motion.npz
    motion: RobotMotion
    robot: RobotModel

    @property
    def folder(self) -> Path:
        return self.path.parent


def open_motion(path: Path | str, robot: str | None = None) -> SavedMotion:
    """``path`` (a motion.npz or a folder holding one) and its robot (see the module docstring)."""
    file = resolve_motion_path(path)
    motion = load_robot_motion(file)
    record = read_robot_record(file) or _report_record(file.parent)
    model = _resolve(motion.robot, robot, record.spec, file)
    check_robot(motion, model, file)
    if record.hash and record.hash != model.identity:
        log.warning(
            "%s was made with robot %r of content hash %s; %s gives %s (its spec or URDF changed): "
            "the motion is used with the robot as it is now",
            file,
            model.spec.name,
            record.hash,
            model.spec.label,
            model.identity,
        )
    return SavedMotion(file, motion, model)


def _report_record(folder: Path) -> RobotRecord:
    """The spec file a ``report.json`` beside the motion names (folders from before motions recorded it)."""
    report = folder / REPORT_FILE
    try:
        spec = json.loads(report.read_text()).get("robot_spec") if report.is_file() else None
    except (OSError, ValueError, AttributeError):
        spec = None
    return RobotRecord(spec=spec if isinstance(spec, str) else "")


def _resolve(name: str, given: str | None, recorded: str, file: Path) -> RobotModel:
    if given is not None:
        return load_robot(given)
    if recorded:
        if not Path(recorded).is_file():
            raise SpecError(
                recorded, "", f"robot {name!r}'s spec, which {file} was made with, is gone; give --robot PATH/spec.toml"
            )
        return load_robot(recorded)
    if name not in available():
        raise UnknownRobotError(name, available())
    return load_robot(name)


def check_robot(motion: RobotMotion, robot: RobotModel, source: Path | str) -> None:
    """Refuse a robot that is not the motion's: another name, or other movable joints."""
    if robot.spec.name != motion.robot:
        raise SpecError(robot.spec.label, "name", f"is {robot.spec.name!r}, but {source} is for robot {motion.robot!r}")
    missing = sorted(set(robot.joint_names) - set(motion.joint_names))
    unknown = sorted(set(motion.joint_names) - set(robot.joint_names))
    if missing or unknown:
        raise InputError(
            str(source),
            f"its joints do not match robot {robot.spec.name!r} ({robot.spec.label}): "
            f"missing {missing[:5]}, unknown {unknown[:5]}",
        )


__all__ = ["SavedMotion", "check_robot", "open_motion"]
