"""Hands the editing stage curled, kept off the body: the arms solved again with the curled fingers.

The IK locks the fingers open (``Retargeter``), so its self-collision limit keeps the open hand's
hull off the thighs; the editing stage curls the fingers afterwards (a fist, a pointing hand, a V
sign), and a curled ring or little finger then reaches into the thigh the open hand hung beside.
``clear_curled_hands`` finds the frames where a curled hand meets another body part (allowed
contact, ``touching``, aside), builds the IK with the fingers locked as curled (the most each
finger joint curls over those frames), and solves the waist, head and arms again there, a little
before and after, on the motion's own base and legs, with the separation task pulling the curled
fingers back out of the thigh they were put into (``Retargeter.solve_upper_body(separate=True)``).
The fingers keep the angles the editing stage gave them.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from harmon.retarget.editing import resolve_upper_body
from harmon.retarget.ik import Retargeter
from harmon.retarget.retarget import RetargetResult, get_retargeter
from harmon.robots.model import RobotModel
from harmon.robots.self_collision import self_collision_model
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

HANDS = ("left_hand", "right_hand")
MARGIN = 0.2  # [s] solved again before and after the frames where a curled hand meets the body


@dataclass(frozen=True)
class ClearedHands:
    """A body whose arms keep the curled hands off the other body parts."""

    body: RobotMotion  # the body (without head and fingers), its arms solved again where needed
    frames: int  # frames solved again (0: the body as it was)
    met: int  # frames where a curled hand met another body part before


def hand_contacts(robot: RobotModel, motion: RobotMotion, touching: dict[str, np.ndarray]) -> np.ndarray:
    """(T,) bool: frames where a hand's link penetrates a link of another body part, pairs of body parts
    ``touching`` allows over a frame ("left_hand/right_hand" -> (T,) bool) left out."""
    checker = self_collision_model(robot)
    keys = ["/".join(sorted((checker.parts[a], checker.parts[b]))) for a, b in checker.pair_index]
    hand = np.array(
        [
            (checker.parts[a] in HANDS or checker.parts[b] in HANDS) and checker.parts[a] != checker.parts[b]
            for a, b in checker.pair_index
        ]
    )
    pairs = np.intersect1d(checker.active, np.flatnonzero(hand))
    q = robot.to_q(motion.root_pos, motion.root_quat, robot.reorder(motion))
    met = np.zeros(motion.num_frames, dtype=bool)
    for t, qt in enumerate(q):
        hit, _ = checker.collide(qt, pairs)
        for key, allowed in touching.items():
            if allowed[t]:
                hit &= np.array([k != key for k in keys])
        met[t] = bool(hit.any())
    return met


def curled_pose(robot: RobotModel, retargeter: Retargeter, motion: RobotMotion, frames: np.ndarray) -> np.ndarray:
    """(nq of the full model) the neutral pose with every joint the IK locks at its farthest from zero
    over ``frames`` (T,) bool: each finger as curled as it gets there."""
    q = robot.to_q(motion.root_pos[0], motion.root_quat[0], robot.neutral_joint_pos())
    joint_pos = robot.reorder(motion)[frames]  # (k, J)
    free = set(retargeter.joint_names)
    for j, name in enumerate(robot.joint_names):
        if name not in free:
            column = joint_pos[:, j]
            q[7 + j] = column[np.argmax(np.abs(column))]
    return q


def clear_curled_hands(
    result: RetargetResult, body: RobotMotion, dressed: RobotMotion, *, robot: RobotModel
) -> ClearedHands:
    """``body`` (the motion ``result``'s targets were solved for, before head and fingers) with its
    upper body solved again where ``dressed`` (the body with the edited fingers) puts a hand into
    another body part."""
    met = hand_contacts(robot, dressed, result.targets.touching)
    if not met.any():
        return ClearedHands(body, 0, 0)
    margin = int(round(MARGIN * body.fps))
    changed = np.convolve(met.astype(float), np.ones(2 * margin + 1), mode="same") > 0
    pose = curled_pose(robot, get_retargeter(robot, result.config), dressed, met)
    retargeter = Retargeter(robot, result.config, locked_pose=pose)
    solved = resolve_upper_body(robot, retargeter, body, result.targets, changed, separate=True)
    log.info("curled hands met the body on %d frames: %d frames solved again", int(met.sum()), int(changed.sum()))
    return ClearedHands(solved.motion, int(changed.sum()), int(met.sum()))


__all__ = ["ClearedHands", "clear_curled_hands", "curled_pose", "hand_contacts"]
