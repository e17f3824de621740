"""Wrist primitives as displacements: the adjust agent's commands at the sampled frames.

Directions are the robot's own at that frame (body frame: x the pelvis heading, y its left,
z up): ``move_up`` / ``move_down`` along world z, ``move_left`` / ``move_right`` along the body's
y, ``move_forward`` / ``move_backward`` along its x. ``move_toward_head`` / ``_chest`` / ``_hip``
move along the line from the wrist to that place (the hip on the wrist's own side), stopping
``STOP_SHORT`` before it rather than passing through. Chained commands apply in order, each
from where the previous one left the wrist.
"""

from __future__ import annotations

import numpy as np

from harmon.agents.commands import Command, Primitives, parse_commands
from harmon.agents.observation import SIDES, Observation
from harmon.agents.schemas import AdjustEntry
from harmon.geometry import heading_to_world

STOP_SHORT = 0.05  # [m] a toward-move ends this far from its place
_BODY_AXES = {
    "move_up": (2, 1.0),
    "move_down": (2, -1.0),
    "move_left": (1, 1.0),
    "move_right": (1, -1.0),
    "move_forward": (0, 1.0),
    "move_backward": (0, -1.0),
}
_PLACES = {"move_toward_head": "head", "move_toward_chest": "chest", "move_toward_hip": "hip"}


def command_step(command: Command, wrist: np.ndarray, side: str, obs: Observation, i: int) -> np.ndarray:
    """(3,) [m] world displacement of one command for a wrist at ``wrist`` (world) at sampled frame i."""
    if command.name == "no_change" or command.distance <= 0.0:
        return np.zeros(3)
    if command.name in _BODY_AXES:
        axis, sign = _BODY_AXES[command.name]
        body = np.zeros(3)
        body[axis] = sign * command.distance
        return heading_to_world(body, obs.heading[i])
    place = _PLACES[command.name]
    target = obs.world[f"{side}_hip" if place == "hip" else place][i]
    d = target - wrist
    dist = float(np.linalg.norm(d))
    if dist <= STOP_SHORT:
        return np.zeros(3)
    return d / dist * min(command.distance, dist - STOP_SHORT)


def chain_offset(commands: tuple[Command, ...], side: str, obs: Observation, i: int) -> np.ndarray:
    """(3,) [m] world displacement of a chain of commands at sampled frame i."""
    start = obs.world[f"{side}_hand"][i]
    wrist = start.copy()
    for c in commands:
        wrist = wrist + command_step(c, wrist, side, obs, i)
    return wrist - start


def sampled_offsets(entries: list[AdjustEntry], obs: Observation, primitives: Primitives) -> dict[str, np.ndarray]:
    """side -> (N, 3) [m] world displacement of each wrist at each sampled frame."""
    out = {side: np.zeros((obs.count, 3)) for side in SIDES}
    for entry in entries:
        i = entry.frame
        for side in SIDES:
            text = getattr(entry.movement, f"{side}_wrist")
            out[side][i] = chain_offset(parse_commands(text, primitives), side, obs, i)
    return out
