"""Self-collision between non-adjacent links, on the URDF's collision geometry.

The robot's self-collision model (``harmon.robots.self_collision``, the one execution uses too):
adjacent links, the links of one hand, the spec's ignored pairs and pairs touching at the neutral
pose are never counted. A frame is
in collision when some pair penetrates deeper than ``DEPTH_TOLERANCE``: the URDF's primitives are
a little larger than the links, so grazing contacts say little. A pair of body parts the description
brings together (``touching``: a clap's hands over the clap) is not counted over its frames.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from harmon.quality.sample import MotionSample
from harmon.robots.self_collision import self_collision_model

DEPTH_TOLERANCE = 0.005  # [m]


@dataclass(frozen=True)
class CollisionQuality:
    frames: int  # frames with a pair deeper than the tolerance
    share: float  # of all frames
    pairs: tuple[str, ...]  # "link/link" of every pair deeper than the tolerance somewhere, most frames first
    max_depth_cm: float  # [cm] deepest penetration

    def as_dict(self) -> dict:
        return {**asdict(self), "pairs": list(self.pairs)}


def collision_quality(sample: MotionSample, touching: dict[str, np.ndarray] | None = None) -> CollisionQuality:
    """``touching``: body-part pair ("left_hand/right_hand") -> (T,) bool frames where it may touch."""
    checker = self_collision_model(sample.robot)
    keys = ["/".join(sorted((checker.parts[a], checker.parts[b]))) for a, b in checker.pair_index]
    frames = 0
    deepest = 0.0
    counts: dict[str, int] = {}
    for t, q in enumerate(sample.q):
        hit, depth = checker.collide(q, checker.active)
        for key, allowed in (touching or {}).items():
            if allowed[t]:
                free = np.array([k == key for k in keys])
                hit &= ~free
                depth[free] = 0.0
        deep = np.flatnonzero(hit & (depth > DEPTH_TOLERANCE))
        deepest = max(deepest, float(depth.max(initial=0.0)))
        if len(deep):
            frames += 1
        for k in deep:
            a, b = checker.pair_index[k]
            name = f"{checker.links[a]}/{checker.links[b]}"
            counts[name] = counts.get(name, 0) + 1
    return CollisionQuality(
        frames=frames,
        share=frames / max(sample.num_frames, 1),
        pairs=tuple(sorted(counts, key=lambda n: -counts[n])),
        max_depth_cm=100 * deepest,
    )


__all__ = ["DEPTH_TOLERANCE", "CollisionQuality", "collision_quality"]
