"""Physical quality of a robot motion: one module per metric family, one entry point.

``assess`` reads the motion's one kinematics sweep (``harmon.kinematics.MotionKinematics``, made
here unless given) and measures foot contact (``feet``), self-collision (``collision``), joint limits
and accelerations (``joints``), tracking of the human (``tracking``, when the human is known) and
standing balance (``balance``); ``checks`` tests them against the table of ``harmon.thresholds``.
The families can be used alone by other tools.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from harmon.kinematics import MotionKinematics
from harmon.quality.balance import balance_quality
from harmon.quality.checks import Check, run_checks
from harmon.quality.collision import collision_quality
from harmon.quality.feet import foot_quality
from harmon.quality.joints import joint_quality
from harmon.quality.sample import MotionSample
from harmon.quality.tracking import tracking_quality
from harmon.retarget.targets import IkTargets
from harmon.robots.model import RobotModel
from harmon.robots.saved import SavedMotion
from harmon.thresholds import THRESHOLDS
from harmon.types import HumanMotion, RobotMotion


@dataclass(frozen=True)
class Quality:
    metrics: dict[str, dict[str, Any] | None]  # family -> field -> value (None: not measurable)
    checks: tuple[Check, ...]

    @property
    def passed(self) -> bool:
        return all(c.passed is not False for c in self.checks)

    @property
    def failed(self) -> tuple[Check, ...]:
        return tuple(c for c in self.checks if c.passed is False)

    def as_dict(self) -> dict[str, Any]:
        return {**self.metrics, "checks": [c.as_dict() for c in self.checks], "passed": self.passed}


def assess(
    motion: RobotMotion,
    human: HumanMotion | None = None,
    *,
    robot: RobotModel,
    targets: IkTargets | None = None,
    collisions: bool = True,
    kinematics: MotionKinematics | None = None,
    touching: dict[str, np.ndarray] | None = None,
) -> Quality:
    """Every metric of ``motion`` on ``robot``; ``human`` (same frames) enables tracking, ``targets``
    (the IK's own, in the motion's frame) makes its keypoint errors exact; ``kinematics`` is the
    motion's sweep when the caller has it already; ``touching`` the body-part pairs the description
    brings together (part pair -> (T,) bool), not counted as collisions there."""
    sample = MotionSample.of(motion, robot, human, kinematics)
    tracking = tracking_quality(sample, targets)
    metrics: dict[str, dict[str, Any] | None] = {
        "feet": foot_quality(sample).as_dict(),
        "collision": collision_quality(sample, touching).as_dict() if collisions else None,
        "joints": joint_quality(sample).as_dict(),
        "tracking": tracking.as_dict() if tracking is not None else None,
        "balance": balance_quality(sample).as_dict(),
    }
    return Quality(metrics, tuple(run_checks(metrics)))


HUMAN_FILE = "human_motion.npy"


def human_beside(saved: SavedMotion) -> HumanMotion | None:
    """The ``human_motion.npy`` beside a saved motion, when there is one with as many frames."""
    from harmon.errors import InputError

    human_path = saved.folder / HUMAN_FILE
    if not human_path.is_file():
        return None
    try:
        joints = np.load(human_path, allow_pickle=False)
    except (ValueError, OSError, EOFError) as exc:
        raise InputError(str(human_path), f"cannot read human motion ({exc})") from None
    if joints.ndim == 3 and len(joints) == saved.motion.num_frames:
        return HumanMotion(joints, fps=saved.motion.fps, source=str(human_path))
    return None


def touching_beside(saved: SavedMotion) -> dict[str, np.ndarray]:
    """The body contacts the description asked for (``report.json`` -> ``retarget.contacts``), as
    part pair -> (T,) bool frames; empty without a report that records them."""
    import json

    from harmon.cues import ContactCue, contact_frames

    path = saved.folder / "report.json"
    try:
        recorded = json.loads(path.read_text()).get("retarget", {}).get("contacts", [])
        contacts = tuple(
            ContactCue(parts=tuple(c["parts"]), start=float(c["start"]), end=float(c["end"])) for c in recorded
        )
    except (OSError, ValueError, TypeError, KeyError, AttributeError):
        return {}
    return contact_frames(contacts, saved.motion.num_frames, saved.motion.fps)


def assess_saved(saved: SavedMotion, *, collisions: bool = True) -> tuple[Quality, HumanMotion | None]:
    """``assess`` of a saved motion on its robot; the human beside it (:func:`human_beside`) enables the
    tracking metrics, the contacts its report recorded (:func:`touching_beside`) are not collisions."""
    human = human_beside(saved)
    touching = touching_beside(saved)
    return assess(saved.motion, human, robot=saved.robot, collisions=collisions, touching=touching), human


__all__ = ["HUMAN_FILE", "THRESHOLDS", "Check", "MotionSample", "Quality", "assess", "assess_saved", "human_beside"]
