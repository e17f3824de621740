"""Contacts seen during a MuJoCo simulation, grouped by body pair with time ranges."""

from __future__ import annotations

from collections import defaultdict
from typing import Any

from harmon.execute.collisions import MERGE_GAP_S
from harmon.robots.model import RobotModel
from harmon.robots.self_collision import body_part

FLOOR = "floor"


class ContactLog:
    """Accumulates ``data.contact`` samples; :meth:`summary` lists them by pair."""

    def __init__(self, model, robot: RobotModel) -> None:
        import mujoco

        self._model = model
        self._body_names = [
            mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, i) or "world" for i in range(model.nbody)
        ]
        self._part = {}
        for name in self._body_names:
            if robot.model.existFrame(name):
                self._part[name] = body_part(robot, name)
        self._feet = set(robot.spec.foot_frames)
        self._times: dict[tuple[str, str], list[float]] = defaultdict(list)
        self._depth: dict[tuple[str, str], float] = defaultdict(float)
        self._step = 0.0
        self._last: float | None = None

    def _name(self, geom: int) -> str:
        if self._model.geom_bodyid[geom] == 0:
            return FLOOR
        return self._body_names[self._model.geom_bodyid[geom]]

    def record(self, data, t: float) -> None:
        if self._last is not None:
            self._step = t - self._last
        self._last = t
        seen = set()
        for c in data.contact[: data.ncon]:
            a, b = sorted((self._name(c.geom1), self._name(c.geom2)))
            self._depth[(a, b)] = max(self._depth[(a, b)], float(-c.dist))
            if (a, b) not in seen:
                seen.add((a, b))
                self._times[(a, b)].append(t)

    def _kind(self, a: str, b: str) -> str:
        if FLOOR in (a, b):
            other = b if a == FLOOR else a
            return "foot-floor" if other in self._feet else "body-floor"
        return "self"

    def summary(self) -> list[dict]:
        out: list[dict[str, Any]] = []
        for (a, b), times in self._times.items():
            ranges: list[list[float]] = []
            for t in times:
                if ranges and t - ranges[-1][1] <= self._step + MERGE_GAP_S:
                    ranges[-1][1] = t
                else:
                    ranges.append([t, t])
            parts = "/".join(sorted(self._part.get(x, x) for x in (a, b)))
            out.append(
                {
                    "bodies": [a, b],
                    "kind": self._kind(a, b),
                    "parts": parts,
                    "samples": len(times),
                    "max_penetration_cm": round(100 * max(self._depth[(a, b)], 0.0), 2),
                    "time_ranges_s": [[round(x, 3), round(y, 3)] for x, y in ranges],
                }
            )
        out.sort(key=lambda d: (d["kind"] != "self", -d["samples"]))
        return out


def count_by_kind(contacts: list[dict]) -> dict[str, int]:
    """Samples with contact, per kind (self, foot-floor, body-floor)."""
    counts: dict[str, int] = defaultdict(int)
    for c in contacts:
        counts[c["kind"]] += c["samples"]
    return dict(counts)


__all__ = ["FLOOR", "ContactLog", "count_by_kind"]
