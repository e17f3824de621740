"""Where a foot can push on the floor, in the foot link's frame.

- ``sole``: the rectangle where the foot touches a flat floor. From the foot's collision primitives
  (what MuJoCo collides): their points within 2 mm of the lowest one, e.g. the bottom lines of the
  GR1's two sole cylinders, x -0.07 ... 0.17 m and y -0.02 ... 0.02 m. A foot without primitives
  (mesh feet) uses the spec's sole rectangle.
- ``contact``: ``sole`` shrunk about its centre by the spec's ``whole_body.support_margin``: the
  controller's contact rectangle (its centre of pressure stays inside), a margin for a foot that
  lands slightly tilted.
- ``zmp``: ``contact`` cut to what the ankle motors can hold with the whole weight on that foot:
  a centre of pressure ``d`` from the ankle pitch axis needs ``m g d`` of ankle torque, so
  ``|d| <= effort / (m g)`` (the GR1T1's 15 N m ankle pitch allows 2.8 cm for 54 kg). The walking
  pattern generator keeps its ZMP inside it during single support.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.execute.physics.legs import Leg
from harmon.robots.model import RobotModel
from harmon.robots.soles import Primitive, link_primitives

GRAVITY = 9.81  # [m/s^2]
LOWEST_TOL = 0.002  # [m] primitive points this close to the lowest one touch the floor


@dataclass(frozen=True)
class Rect:
    """Axis-aligned rectangle in a foot frame [m]."""

    x0: float
    x1: float
    y0: float
    y1: float

    @property
    def center(self) -> np.ndarray:
        return np.array([0.5 * (self.x0 + self.x1), 0.5 * (self.y0 + self.y1)])

    @property
    def length(self) -> float:
        return self.x1 - self.x0

    @property
    def width(self) -> float:
        return self.y1 - self.y0

    def scaled(self, ratio: float) -> Rect:
        cx, cy = self.center
        hx, hy = 0.5 * ratio * self.length, 0.5 * ratio * self.width
        return Rect(cx - hx, cx + hx, cy - hy, cy + hy)

    def cut(self, x0: float, x1: float, y0: float, y1: float) -> Rect:
        """The part inside the given bounds (this rectangle itself where they miss it)."""
        nx0, nx1, ny0, ny1 = max(self.x0, x0), min(self.x1, x1), max(self.y0, y0), min(self.y1, y1)
        if nx1 <= nx0:
            nx0, nx1 = self.x0, self.x1
        if ny1 <= ny0:
            ny0, ny1 = self.y0, self.y1
        return Rect(nx0, nx1, ny0, ny1)

    def corners(self) -> np.ndarray:
        """(4, 2) [m] counter-clockwise."""
        return np.array([[self.x0, self.y0], [self.x1, self.y0], [self.x1, self.y1], [self.x0, self.y1]])


@dataclass(frozen=True)
class FootSupport:
    link: str  # foot link
    sole_z: float  # [m] height of the sole plane in the link frame (negative: below it)
    sole: Rect
    contact: Rect
    zmp: Rect

    def as_dict(self) -> dict:
        def rect(r: Rect) -> list[float]:
            return [round(float(v), 4) for v in (r.x0, r.x1, r.y0, r.y1)]

        return {
            "link": self.link,
            "sole_xy": rect(self.sole),
            "contact_xy": rect(self.contact),
            "zmp_xy": rect(self.zmp),
        }


def foot_support(robot: RobotModel, leg: Leg, margin: float, mass: float) -> FootSupport:
    """The support of ``leg``'s foot for a robot of ``mass`` [kg] (see the module docstring)."""
    shapes = link_primitives(robot.urdf_text, leg.foot)
    if shapes:
        points = np.concatenate([_bottom_points(s) for s in shapes])  # (P, 3) in the link frame
        low = points[:, 2].min()
        touch = points[points[:, 2] <= low + LOWEST_TOL]
        sole = Rect(touch[:, 0].min(), touch[:, 0].max(), touch[:, 1].min(), touch[:, 1].max())
        sole_z = float(low)
    else:
        spec = robot.spec.sole
        sole = Rect(
            spec.center_x - spec.half_length,
            spec.center_x + spec.half_length,
            spec.center_y - spec.half_width,
            spec.center_y + spec.half_width,
        )
        sole_z = -spec.offset
    contact = sole.scaled(margin)
    zmp = contact
    weight = mass * GRAVITY  # [N]
    for ankle in leg.ankles:
        reach = ankle.effort / weight  # [m] centre-of-pressure offset the ankle holds
        if ankle.axis == "pitch":
            zmp = zmp.cut(ankle.origin[0] - reach, ankle.origin[0] + reach, -np.inf, np.inf)
        else:
            zmp = zmp.cut(-np.inf, np.inf, ankle.origin[1] - reach, ankle.origin[1] + reach)
    return FootSupport(leg.foot, sole_z, sole, contact, zmp)


def _bottom_points(shape: Primitive) -> np.ndarray:
    """(P, 3) points of a primitive that can be its lowest on a flat floor (link frame, foot flat)."""
    if shape.kind == "sphere":
        return (shape.center - np.array([0.0, 0.0, shape.size[0]]))[None]
    if shape.kind == "box":
        half = 0.5 * np.asarray(shape.size)
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        return shape.center + (signs * half) @ shape.rot.T
    radius, length = shape.size
    axis = shape.rot[:, 2]  # cylinder axis in the link frame
    down = np.array([0.0, 0.0, -1.0]) - axis * (-axis[2])  # -z without its component along the axis
    if np.linalg.norm(down) < 1e-6:  # upright cylinder: its bottom disc
        rim = [np.array([radius * np.cos(a), radius * np.sin(a), 0.0]) for a in np.linspace(0, 2 * np.pi, 8, False)]
    else:
        rim = [radius * down / np.linalg.norm(down)]
    ends = [shape.center + s * 0.5 * length * axis for s in (-1.0, 1.0)]
    return np.array([e + r for e in ends for r in rim])
