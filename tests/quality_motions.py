"""Small robot motions for the quality tests: a retargeted standing human and altered copies."""

from __future__ import annotations

from dataclasses import replace
from functools import cache

import numpy as np

from harmon.retarget import retarget
from harmon.robots import load_robot
from harmon.skeleton import INDEX
from harmon.types import HumanMotion
from tests.edit_humans import LOWER, UPPER, standing_pose


@cache
def standing():
    """(RetargetResult, HumanMotion) of a robot-proportioned human standing still for 2 s at 30 fps, the
    arms hanging 20 degrees out (straight down, the robot's hands would touch its thighs)."""
    robot = load_robot("gr1t1")
    joints = standing_pose(robot)
    for side, out in (("l", 1.0), ("r", -1.0)):
        sh = joints[INDEX[f"{side}_shoulder"]]
        down = np.array([0.0, out * np.sin(np.radians(20)), -np.cos(np.radians(20))])
        joints[INDEX[f"{side}_elbow"]] = sh + UPPER * down
        joints[INDEX[f"{side}_wrist"]] = sh + (UPPER + LOWER) * down
    human = HumanMotion(np.repeat(joints[None], 60, axis=0), fps=30.0, source="synthetic standing")
    return retarget(human, robot), human


def shifted(motion, velocity=(0.0, 0.0, 0.0), offset=(0.0, 0.0, 0.0)):
    """``motion`` moved rigidly by ``offset`` [m] plus ``velocity`` [m/s] times time."""
    t = np.arange(motion.num_frames)[:, None] / motion.fps
    return replace(motion, root_pos=motion.root_pos + np.asarray(offset) + t * np.asarray(velocity))


def with_joint(motion, robot, joint, values):
    """``motion`` with the trajectory of ``joint`` replaced by ``values`` (T,) [rad] (mimic rules kept)."""
    q = robot.reorder(motion).copy()
    q[:, robot.index(joint)] = values
    return replace(motion, joint_names=robot.joint_names, joint_pos=robot.apply_mimic(q))
