"""Spatial goals read from a description, checked against the robot's keypoints.

A goal says where one hand should be: above the head, at the face / head / chest / hip, out to
its side, to the left or right, in front. ``error`` gives the body-frame vector [m] that would
bring the hand to where the goal holds with a small margin (zero when it already holds).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from harmon.agents.observation import Observation
from harmon.agents.offline.words import clauses, side_in, without_idioms

ABOVE_HEAD_MARGIN = 0.05  # [m] hand above the head frame counts as "above the head"
ABOVE_HEAD_TARGET = 0.12  # [m] where an adjustment aims
NEAR = {"head": 0.20, "face": 0.20, "chest": 0.20, "hip": 0.18}  # [m] counts as "at"
NEAR_TARGET = 0.10  # [m] an adjustment aims this close
FACE_FORWARD = 0.10  # [m] the face lies ahead of the head frame
SIDE_REACH = 0.30  # [m] hand this far out from its shoulder counts as "to the side"
SIDE_TARGET = 0.40
FORWARD_REACH = 0.35  # [m] hand this far ahead of the pelvis counts as "in front"
FORWARD_TARGET = 0.45
CROSS = 0.10  # [m] a hand this far across the midline counts as "to the other side"
CROSS_TARGET = 0.18


@dataclass(frozen=True)
class Goal:
    side: str  # left | right
    kind: str  # above_head | near | outward | forward | across
    place: str = ""  # for "near": head | face | chest | hip
    phrase: str = ""

    def describe(self) -> str:
        return {
            "above_head": "above the head",
            "near": f"at the {self.place}",
            "outward": f"out to the {self.side}",
            "forward": "in front of the body",
            "across": f"across to the {'right' if self.side == 'left' else 'left'}",
        }[self.kind]

    def _target_point(self, obs: Observation, i: int) -> np.ndarray:
        p = obs.points
        if self.place == "face":
            return p["head"][i] + np.array([FACE_FORWARD, 0.0, 0.0])
        if self.place == "hip":
            return p[f"{self.side}_hip"][i]
        return p[self.place][i]

    def error(self, obs: Observation, i: int, hand: np.ndarray | None = None) -> np.ndarray:
        """(3,) [m] body-frame move of the hand that would satisfy the goal at sampled frame i
        (for the hand where it is, or at ``hand`` (3,) body frame)."""
        hand = obs.hand(self.side)[i] if hand is None else hand
        out = np.zeros(3)
        sign = 1.0 if self.side == "left" else -1.0
        if self.kind == "above_head":
            gap = obs.points["head"][i][2] + ABOVE_HEAD_TARGET - hand[2]
            if hand[2] <= obs.points["head"][i][2] + ABOVE_HEAD_MARGIN:
                out[2] = gap
        elif self.kind == "near":
            target = self._target_point(obs, i)
            d = target - hand
            dist = float(np.linalg.norm(d))
            if dist > NEAR[self.place]:
                out = d * (1.0 - NEAR_TARGET / dist)
        elif self.kind == "outward":
            shoulder = obs.points[f"{self.side}_shoulder"][i]
            if sign * (hand[1] - shoulder[1]) < SIDE_REACH:
                out[1] = sign * SIDE_TARGET - (hand[1] - shoulder[1])
        elif self.kind == "forward":
            if hand[0] < FORWARD_REACH:
                out[0] = FORWARD_TARGET - hand[0]
        elif self.kind == "across" and -sign * hand[1] < CROSS:
            out[1] = -sign * CROSS_TARGET - hand[1]
        return out

    def holds(self, obs: Observation, i: int) -> bool:
        return bool(np.linalg.norm(self.error(obs, i)) < 1e-9)


def _kinds(text: str) -> list[tuple[str, str]]:
    """(kind, place) goals one clause asks of a hand."""
    out: list[tuple[str, str]] = []
    if re.search(r"\b(above|over|overhead|over (his|her|its|their|the) head|up high|up in the air|to the sky)\b", text):
        out.append(("above_head", ""))
    elif re.search(r"\b(face|mouth|nose|eyes?|cheeks?|chin|forehead)\b", text):
        out.append(("near", "face"))
    elif re.search(r"\b(head|ears?|hair)\b", text):
        out.append(("near", "head"))
    elif re.search(r"\b(chest|heart|breast)\b", text):
        out.append(("near", "chest"))
    elif re.search(r"\b(hips?|waist)\b", text):
        out.append(("near", "hip"))
    if out:
        return out
    if re.search(
        r"\b(to the|out to the|to (his|her|its|their)) sides?\b|\bsideways\b|\boutward\b|\bspread\w* (his|her|its|the)? ?arms\b",
        text,
    ):
        out.append(("outward", ""))
    m = re.search(r"\b(?:to|toward|towards) (?:the|his|her|its|their) (left|right)\b|\b(left|right)ward\b", text)
    if m:
        out.append(("direction", m.group(1) or m.group(2)))
    if re.search(r"\b(forward|forwards|in front|ahead|out in front)\b", text):
        out.append(("forward", ""))
    if not out and re.search(r"\b(rais\w*|lift\w*|reach\w* up|put\w* up|hold\w* up|up)\b", text):
        out.append(("above_head", ""))
    return out


def parse_goals(text: str) -> list[Goal]:
    """Goals of every clause; a clause without a side names the right hand, or the last one named."""
    goals: list[Goal] = []
    last = "right"
    for c in clauses(text):
        side = side_in(c.text)
        words = without_idioms(c.text)
        if side is None:
            side = last
        elif side != "both":
            last = side
        for kind, place in _kinds(words):
            for s in ("left", "right") if side == "both" else (side,):
                if kind == "direction":
                    kind_s = "outward" if place == s else "across"
                    goals.append(Goal(s, kind_s, "", c.text))
                else:
                    goals.append(Goal(s, kind, place, c.text))
    unique: dict[tuple[str, str, str], Goal] = {}
    for g in goals:
        unique.setdefault((g.side, g.kind, g.place), g)
    return list(unique.values())


def required_frames(obs: Observation, side: str) -> np.ndarray:
    """Sampled frames where a goal of this hand must hold: where the hand is doing its gesture
    (at least half its largest excursion away from its start), or the inner frames when no
    sampled frame catches it doing so (a hand that hardly moves)."""
    engaged = np.flatnonzero(obs.engaged_sampled(side))
    if obs.active_window(side) is not None and len(engaged):
        return engaged
    n = obs.count
    return np.arange(1, n - 1) if n > 2 else np.arange(n)
