"""Offline judge and adjust: geometric checks of the keypoints, primitives that shrink the error.

The judge reads the spatial goals of the description (``goals.py``) and checks each at the
sampled frames where its hand is moving. The adjust agent turns each failing frame's error
vector into wrist commands: with fixed primitives it greedily adds the command that brings the
hand closest to the goal (at most ``MAX_CHAIN`` per wrist and frame); with flexible primitives it
gives each axis its exact distance.
"""

from __future__ import annotations

import numpy as np

from harmon.agents.commands import DISTANCES, MAX_DISTANCE, Command, Primitives, format_commands
from harmon.agents.observation import Observation
from harmon.agents.offline.goals import Goal, parse_goals, required_frames
from harmon.agents.schemas import SIDES

MAX_CHAIN = 3
MIN_GAIN = 0.02  # [m] a command must bring the hand at least this much closer
_COLOUR = {"left": "left (red)", "right": "right (green)"}
_AXES = {
    "move_up": np.array([0.0, 0.0, 1.0]),
    "move_down": np.array([0.0, 0.0, -1.0]),
    "move_left": np.array([0.0, 1.0, 0.0]),
    "move_right": np.array([0.0, -1.0, 0.0]),
    "move_forward": np.array([1.0, 0.0, 0.0]),
    "move_backward": np.array([-1.0, 0.0, 0.0]),
}
_PLACES = {"move_toward_head": "head", "move_toward_chest": "chest", "move_toward_hip": "hip"}


def failures(goals: list[Goal], obs: Observation) -> dict[str, dict[int, list[Goal]]]:
    """side -> {sampled frame: the goals of that hand that do not hold there}."""
    out: dict[str, dict[int, list[Goal]]] = {s: {} for s in SIDES}
    for g in goals:
        for i in required_frames(obs, g.side):
            if not g.holds(obs, int(i)):
                out[g.side].setdefault(int(i), []).append(g)
    return out


def _residual(goals: list[Goal], obs: Observation, i: int, hand: np.ndarray) -> float:
    """[m] how far a hand at ``hand`` (body frame) is from meeting every goal at sampled frame i."""
    return float(np.linalg.norm(sum((g.error(obs, i, hand) for g in goals), np.zeros(3))))


def judge_answer(text: str, obs: Observation) -> dict:
    goals = parse_goals(text)
    seen = []
    for side in SIDES:
        hand = obs.hand(side)
        top = int(np.argmax(hand[:, 2]))
        seen.append(
            f"the {_COLOUR[side]} hand is highest at frame {top} "
            f"({100 * hand[top, 2]:.0f} cm up, {100 * hand[top, 0]:.0f} cm forward, {100 * hand[top, 1]:.0f} cm left)"
        )
    robot_motion = "; ".join(seen)
    if not goals:
        return {
            "robot_motion": robot_motion,
            "reasoning": "the description places no hand anywhere checkable",
            "success": True,
            "suggestion": "No suggestion",
        }
    fails = failures(goals, obs)
    wanted = "; ".join(f"the {_COLOUR[g.side]} hand {g.describe()}" for g in goals)
    if not any(fails.values()):
        return {
            "robot_motion": robot_motion,
            "reasoning": f"the description asks for {wanted}, and the robot does it",
            "success": True,
            "suggestion": "No suggestion",
        }
    advice = []
    for g in goals:
        frames = sorted(i for i, missed in fails[g.side].items() if g in missed)
        if frames:
            advice.append(
                f"The robot's {_COLOUR[g.side]} arm should bring the hand {g.describe()} "
                f"at frame{'s' if len(frames) > 1 else ''} {', '.join(map(str, frames))}."
            )
    return {
        "robot_motion": robot_motion,
        "reasoning": f"the description asks for {wanted}, which the robot misses",
        "success": False,
        "suggestion": " ".join(advice),
    }


def _move(name: str, distance: float, hand: np.ndarray, obs: Observation, i: int, side: str) -> np.ndarray:
    if name in _AXES:
        return distance * _AXES[name]
    place = _PLACES[name]
    target = obs.points[f"{side}_hip" if place == "hip" else place][i]
    d = target - hand
    dist = float(np.linalg.norm(d))
    return d / max(dist, 1e-9) * min(distance, max(dist - 0.05, 0.0))


def choose_commands(
    goals: list[Goal], obs: Observation, i: int, side: str, primitives: Primitives
) -> tuple[Command, ...]:
    """Wrist commands that bring the hand at sampled frame i to where its ``goals`` hold."""
    hand = obs.hand(side)[i].copy()
    if primitives == "flexible":
        error = sum((g.error(obs, i) for g in goals), np.zeros(3))
        out: list[Command] = []
        for axis, (pos, neg) in enumerate(
            (("move_forward", "move_backward"), ("move_left", "move_right"), ("move_up", "move_down"))
        ):
            value = float(error[axis])
            name, left = (pos if value > 0 else neg), abs(value)
            while left >= MIN_GAIN and len(out) < 2 * MAX_CHAIN:  # longer than one command allows: chain
                out.append(Command(name, round(min(left, MAX_DISTANCE), 3)))
                left -= MAX_DISTANCE
        return tuple(out) or (Command("no_change", 0.0),)
    chosen: list[Command] = []
    shoulder = obs.points[f"{side}_shoulder"][i]

    def cost(point: np.ndarray) -> float:
        # a target past the arm's reach cannot be met: count the overreach as error too
        return _residual(goals, obs, i, point) + max(float(np.linalg.norm(point - shoulder)) - obs.arm_reach, 0.0)

    for _ in range(MAX_CHAIN):
        now = cost(hand)
        if now == 0.0:
            break
        best, best_left = None, now
        for name, distance in DISTANCES.items():
            if name == "no_change":
                continue
            moved = hand + _move(name, distance, hand, obs, i, side)
            left = cost(moved)
            if left < best_left - MIN_GAIN or (left == 0.0 < best_left):
                best, best_left = (name, moved), left
        if best is None:
            break
        chosen.append(Command(best[0], DISTANCES[best[0]]))
        hand = best[1]
    return tuple(chosen) or (Command("no_change", 0.0),)


def adjust_answer(text: str, obs: Observation, primitives: Primitives) -> list[dict]:
    fails = failures(parse_goals(text), obs)
    out = []
    for i in range(obs.count):
        movement, why = {}, []
        for side in SIDES:
            missed = fails[side].get(i)
            if not missed:
                movement[f"{side}_wrist"] = "no_change"
                why.append(f"{_COLOUR[side]} wrist: fine here")
                continue
            commands = choose_commands(missed, obs, i, side, primitives)
            movement[f"{side}_wrist"] = format_commands(commands, primitives)
            gap = _residual(missed, obs, i, obs.hand(side)[i])
            why.append(f"{_COLOUR[side]} wrist: {100 * gap:.0f} cm short of {', '.join(g.describe() for g in missed)}")
        out.append({"frame": i, "reasoning": "; ".join(why), "movement": movement})
    return out
