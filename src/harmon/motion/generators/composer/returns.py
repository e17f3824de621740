"""Walking back: where the body stands before each block (the plan's paths followed at their natural
parameters), so that "walks back to the start" goes back there, whatever the way out was.

A walk "back to the start" goes from where the body is to where the motion began; a walk "back"
after travelling does the same, and without travel before it is a walk backward. The synthesiser
draws such a walk from the root's real position (``locomotion``), so a way out stretched to a
requested duration still ends at the start.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harmon.motion.generators.composer.blocks import Block
from harmon.motion.generators.composer.kinds import behaviour, kind_of
from harmon.motion.generators.composer.limits import Caps
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.resolve_travel import BACK, START

ARRIVED = 0.15  # [m] nearer the start than this, there is no way back to walk
AHEAD = 60.0  # [deg] the start within this of the heading: walk forward to it; beyond 180 - AHEAD: backward


def resolve_returns(blocks: list[Block], caps: Caps) -> list[Block]:
    """The blocks with every walk back given its way and distance to the start."""
    pose = np.zeros(3)  # (x, y, heading) [m, m, rad] of the body before the block
    travelled = False
    for block in blocks:
        body: list[Action] = []
        for a in block.body:
            if a.target in (START, BACK) and kind_of(a.kind).path == "gait":
                found = _way_back(a, pose, travelled, caps)
                if found is None:
                    continue
                a = found
            body.append(a)
            dx, dy, dyaw = behaviour(a).moves(a)
            c, s = np.cos(pose[2]), np.sin(pose[2])
            travelled = travelled or np.hypot(dx, dy) > 0.05
            pose = pose + np.array([c * dx - s * dy, s * dx + c * dy, dyaw])
        block.body = body
    return [b for b in blocks if b.body or b.head or b.hands]


def _way_back(a: Action, pose: np.ndarray, travelled: bool, caps: Caps) -> Action | None:
    """The walk back to the start from ``pose``; a plain walk backward for "back" with no way out."""
    if a.target == BACK and not travelled:
        return replace(a, target=None, direction="backward")
    c, s = np.cos(pose[2]), np.sin(pose[2])
    local = np.array([c * -pose[0] + s * -pose[1], -s * -pose[0] + c * -pose[1]])  # the start, heading frame
    distance = float(np.hypot(*local))
    if distance < ARRIVED:
        caps.note(f'not done: "{a.phrase or a.kind}" (the body is already at the start)')
        return None
    bearing = float(np.degrees(np.arctan2(local[1], local[0])))
    if abs(bearing) <= AHEAD:
        direction = "forward"
    elif abs(bearing) >= 180.0 - AHEAD:
        direction = "backward"
    else:
        direction = "left" if bearing > 0 else "right"
    return replace(a, target=START, direction=direction, distance=round(distance, 3))
