"""What the planned whole-body motion asks of the lower body, tick by tick, in its own world.

From :meth:`ExecutionPlan.whole_body_motion` (the enveloped joints on the planned root path at the
control rate): the centre of mass, each foot frame (the ZMP-region centre on the sole plane, as
the controller's ``left_foot`` / ``right_foot``), the contact schedule, the root orientation and the
leg joints. Standing segments follow these; walking segments follow the walking pattern generator.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.execute.balance import center_of_mass
from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.physics.control_model import ControlModel
from harmon.execute.physics.schedule import contact_schedule, flight_share
from harmon.geometry import quat_to_matrix
from harmon.robots.model import RobotModel
from harmon.robots.soles import lowest_point
from harmon.types import RobotMotion

SIDES = ("left", "right")
STEP_M = 0.1  # [m] a foot moved this far on the floor has stepped
STEP_RAD = np.deg2rad(20.0)


@dataclass(frozen=True)
class MotionReference:
    rate: float  # [Hz]
    com: np.ndarray  # (N, 3) [m]
    feet: np.ndarray  # (N, 2, 4, 4) left / right foot frame in the motion's world
    down: np.ndarray  # (N, 2) bool: contact schedule
    trunk: np.ndarray  # (N, 3, 3) root link orientation
    legs: np.ndarray  # (N, L) [rad] leg joints, in ``leg_joints`` order
    leg_joints: tuple[str, ...]
    flight_share: float  # share of ticks the motion has both feet off the floor
    flight: np.ndarray  # (N,) bool: ticks the motion has both feet off the floor (``down`` fills them)

    def __len__(self) -> int:
        return len(self.com)

    def steps_during(self, start: float, end: float) -> bool:
        """Whether a foot of the motion stands in two places between ``start`` and ``end`` [s]:
        its positions while down spread over more than ``STEP_M`` or turn more than ``STEP_RAD``
        (a kick lifts a foot and puts it back: no step)."""
        first, last = (int(np.clip(round(t * self.rate), 0, len(self) - 1)) for t in (start, end))
        for side in range(2):
            down = self.down[first : last + 1, side] & ~self.flight[first : last + 1]
            feet = self.feet[first : last + 1, side][down]
            if len(feet) < 2:
                continue
            shift = np.linalg.norm(feet[:, :2, 3] - feet[0, :2, 3], axis=1).max()
            heading = np.unwrap(np.arctan2(feet[:, 1, 0], feet[:, 0, 0]))
            if shift > STEP_M or np.ptp(heading) > STEP_RAD:
                return True
        return False


def motion_reference(
    robot: RobotModel, control: ControlModel, motion: RobotMotion, config: PhysicsConfig
) -> MotionReference:
    """The reference of ``motion`` (module docstring)."""
    frames = [leg.foot for leg in control.legs]
    pos, rot = robot.motion_frames(motion, frames)  # (N, 2, 3), (N, 2, 3, 3)
    heights = np.column_stack([lowest_point(robot, frames[i], pos[:, i], rot[:, i]) for i in range(2)])
    feet = np.tile(np.eye(4), (motion.num_frames, 2, 1, 1))
    for i, side in enumerate(SIDES):
        support = control.supports[side]
        local = np.array([*support.zmp.center, support.sole_z])
        feet[:, i, :3, :3] = rot[:, i]
        feet[:, i, :3, 3] = pos[:, i] + np.einsum("tij,j->ti", rot[:, i], local)
    legs = tuple(j for leg in control.legs for j in leg.joints)
    return MotionReference(
        rate=motion.fps,
        com=center_of_mass(robot, motion),
        feet=feet,
        down=contact_schedule(heights, motion.fps, config.contact_height, config.min_phase_s),
        trunk=quat_to_matrix(motion.root_quat),
        legs=robot.reorder(motion)[:, robot.indices(legs)],
        leg_joints=legs,
        flight_share=flight_share(heights, config.contact_height),
        flight=np.all(heights > config.contact_height, axis=1),
    )
