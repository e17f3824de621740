"""Arm poses that put a hand on a body landmark or a point: two-bone IK in the chest frame."""

from __future__ import annotations

import numpy as np

from harmon.motion.generators.composer.body import REFERENCE_HEIGHT, Body, two_bone
from harmon.motion.generators.composer.synth.arm_poses import mirror

# Landmarks of the LEFT side in the chest (spine3) frame of the reference body [m], relative to
# the centre of the head ("head" base) or to the chest joint ("chest" base).
HEAD_CENTRE = (0.05, 0.0, 0.09)  # [m] centre of the head from the neck joint (reference body, chest frame)
_HEAD_MARKS: dict[str, tuple[float, float, float]] = {
    "head": (0.03, 0.075, 0.085),  # side of the head, above the ear
    "head_top": (-0.01, 0.04, 0.135),
    "forehead": (0.1, 0.045, 0.06),
    "face": (0.125, 0.05, -0.055),  # wrist under the palm that covers the face
    "eyes": (0.12, 0.045, -0.02),
    "mouth": (0.12, 0.02, -0.075),
    "chin": (0.1, 0.02, -0.1),
    "ear": (0.0, 0.1, -0.02),
    "neck": (0.07, 0.04, -0.13),
}
_CHEST_MARKS: dict[str, tuple[float, float, float]] = {
    "chest": (0.15, 0.06, 0.02),
    "heart": (0.15, 0.07, 0.02),
    "belly": (0.16, 0.06, -0.18),
    "hips": (0.0, 0.18, -0.24),
    "waist": (0.03, 0.17, -0.2),
    "shoulder": (0.08, -0.17, 0.13),  # the opposite shoulder
    "knees": (0.25, 0.12, -0.55),
}
# Where the elbow points for each landmark (left arm, chest frame).
_POLES: dict[str, tuple[float, float, float]] = {
    "head": (0.1, 1.0, 0.25),
    "head_top": (0.1, 1.0, 0.3),
    "forehead": (0.1, 1.0, -0.1),
    "face": (0.1, 0.4, -1.0),
    "eyes": (0.1, 0.5, -1.0),
    "mouth": (0.0, 0.4, -1.0),
    "chin": (0.0, 0.4, -1.0),
    "ear": (0.0, 1.0, -0.2),
    "neck": (0.0, 0.6, -1.0),
    "chest": (0.0, 0.6, -1.0),
    "heart": (0.0, 0.6, -1.0),
    "belly": (-0.2, 0.7, -1.0),
    "hips": (-0.6, 1.0, 0.0),
    "waist": (-0.6, 1.0, 0.0),
    "shoulder": (0.0, 0.3, -1.0),
    "knees": (0.0, 0.3, -1.0),
}
LANDMARKS = tuple(_HEAD_MARKS) + tuple(_CHEST_MARKS)


def landmark(body: Body, name: str, side: int) -> np.ndarray:
    """(3,) [m] chest-frame point a hand of ``side`` (0 left, 1 right) goes to for ``name``."""
    k = body.height / REFERENCE_HEIGHT
    if name in _HEAD_MARKS:
        centre = body.in_chest("neck") + np.array(HEAD_CENTRE) * k
        return centre + mirror(np.array(_HEAD_MARKS[name]) * k, side)
    return mirror(np.array(_CHEST_MARKS[name]) * k, side)


def pole_for(name: str, side: int) -> np.ndarray:
    return mirror(np.array(_POLES.get(name, (0.0, 0.5, -1.0))), side)


def reach(body: Body, side: int, target: np.ndarray, pole: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Upper-arm and forearm directions (chest frame) putting the wrist of ``side`` at ``target``."""
    shoulder = body.shoulder_in_chest(side)
    elbow, wrist = two_bone(shoulder, np.asarray(target, float), np.asarray(pole, float), body.upper_arm, body.forearm)
    upper = (elbow - shoulder) / body.upper_arm
    lower = (wrist - elbow) / body.forearm
    return upper, lower


def reach_landmark(body: Body, side: int, name: str, offset: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Arm directions putting the wrist on a named landmark (plus an optional chest-frame offset)."""
    target = landmark(body, name, side)
    if offset is not None:
        target = target + offset
    return reach(body, side, target, pole_for(name, side))
