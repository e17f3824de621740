"""Putting the pieces together: Q* = body (Q_b) + fingers (Q_f) + head (Q_h); the T-pose start.

``compose`` writes the head and finger trajectories into a body motion's joint columns (mimic
joints follow). ``t_pose_start`` builds the vlm-only baseline's starting point: legs and pelvis
from the retargeted motion, waist, arms and head at the robot's T pose, and IK targets to match
(``harmon.retarget.with_upper_body``) so that re-solving edits that pose.
"""

from __future__ import annotations

import numpy as np

from harmon.edit.fingers import FingerTrajectory, finger_joints
from harmon.edit.head import HeadTrajectory
from harmon.retarget import RetargetResult, with_upper_body
from harmon.robots import RobotModel
from harmon.types import RobotMotion


def with_joints(
    motion: RobotMotion, robot: RobotModel, joint_pos: np.ndarray, source: str | None = None
) -> RobotMotion:
    """``motion`` with a new (T, J) joint matrix in the robot's order, mimic joints applied."""
    return RobotMotion(
        robot=motion.robot,
        fps=motion.fps,
        joint_names=robot.joint_names,
        joint_pos=robot.apply_mimic(joint_pos),
        root_pos=motion.root_pos,
        root_quat=motion.root_quat,
        text=motion.text,
        source=source if source is not None else motion.source,
    )


def compose(
    body: RobotMotion,
    robot: RobotModel,
    head: HeadTrajectory | None,
    fingers: FingerTrajectory | None,
    zero_head_and_fingers: bool = False,
) -> RobotMotion:
    """The whole-body motion: ``body`` with the head and finger joints replaced.

    ``head`` None keeps the body's own head joints; ``fingers`` None leaves the fingers as they
    are; ``zero_head_and_fingers`` sets both to zero (the no-head-finger baseline).
    """
    q = robot.reorder(body).copy()
    head_cols = robot.group_indices("head")
    finger_cols = robot.indices(finger_joints(robot))
    if zero_head_and_fingers:
        q[:, head_cols] = 0.0
        q[:, finger_cols] = 0.0
    else:
        if head is not None:
            cols = robot.indices(head.joint_names)
            if head.additive:  # head cues carried by the waist: on top of the body's own waist motion
                q[:, cols] = np.clip(q[:, cols] + head.values, robot.lower[cols], robot.upper[cols])
            else:
                q[:, cols] = head.values
        if fingers is not None:
            q[:, robot.indices(fingers.joint_names)] = fingers.values
    return with_joints(body, robot, q)


def t_pose_start(result: RetargetResult, robot: RobotModel) -> RetargetResult:
    """The retargeted result with waist, arms and head replaced by the static T pose."""
    motion = result.motion
    q = robot.reorder(motion).copy()
    t_pose = robot.t_pose_joint_pos()
    cols = robot.indices(robot.spec.upper_body_joints)
    q[:, cols] = t_pose[cols]
    start = with_joints(motion, robot, q, source=f"{motion.source} (T-pose upper body)".strip())
    return with_upper_body(result, start, robot=robot)
