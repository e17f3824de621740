"""References of a standing segment: the motion's own lower body, kept in balance.

At the segment's start the motion's world is anchored on the simulated robot: the planar
transform taking the motion's standing feet (their mid-frame) onto where the simulated feet stand.
Then, tick by tick:

- feet: the motion's contact schedule; a foot scheduled down is held flat where its contact
  begins (:func:`held_while_down`); a lifted foot follows the motion's foot frame, shifted on the
  floor with the body by the balancing shift of the centre of mass (below);
- centre of mass: planned on the linear inverted pendulum with placo's ``LIPM`` (ZMP preview
  control as a QP, as the walking pattern generator does): from the measured centre of mass and
  its velocity, its ZMP inside the support polygon of the scheduled feet at every pendulum step (the
  hull of their ``zmp`` regions), tracking the motion's own centre of mass clamped into that
  polygon shrunk to ``com_support_share`` about its middle (a reference on the very edge leaves
  nothing to correct a disturbance with). The pendulum sees a lift-off coming and moves over the
  standing foot before it; its height is the motion's, up to that of the robot with its knees bent
  ``TOP_KNEE`` (straight knees are singular; a jump's rise would need the feet off the floor),
  moved at most ``VERTICAL_ACCEL`` up or down (:func:`vertical_reference`);
- root orientation and leg posture: the motion's, the legs held as at take-off through a flight.

Where the clamp moves the centre of mass, the motion asked for more than balance allows; the gap is
what the report calls the departure.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d
from scipy.spatial import ConvexHull, QhullError

from harmon.execute.physics.balance import plan_balance
from harmon.execute.physics.config import PhysicsConfig
from harmon.execute.physics.control_model import ControlModel
from harmon.execute.physics.footsteps import compose, relative
from harmon.execute.physics.motion_reference import SIDES, MotionReference
from harmon.execute.safety import JointLimits, limit_trajectory
from harmon.geometry import matrix_heading, rot_z

VERTICAL_ACCEL = 0.3 * 9.81  # [m/s^2] most the standing centre of mass accelerates up or down
VERTICAL_SMOOTHING_S = 0.05  # [s] Gaussian sigma on the motion's centre-of-mass height before that limit
VERTICAL_SPEED = 1.0  # [m/s]


@dataclass(frozen=True)
class Anchor:
    """Planar transform from the motion's world to the simulation's: (x, y, yaw)."""

    pose: np.ndarray  # (3,)

    def rotation(self) -> np.ndarray:
        return rot_z(float(self.pose[2]))

    def points(self, p: np.ndarray) -> np.ndarray:
        """(..., 3) motion-world points in the simulation's world."""
        return np.asarray(p) @ self.rotation().T + np.array([self.pose[0], self.pose[1], 0.0])

    def frames(self, frames: np.ndarray) -> np.ndarray:
        """(..., 4, 4) motion-world frames in the simulation's world."""
        out = np.array(frames, dtype=float, copy=True)
        out[..., :3, :3] = self.rotation() @ out[..., :3, :3]
        out[..., :3, 3] = self.points(out[..., :3, 3])
        return out


def planar(frame: np.ndarray) -> np.ndarray:
    """(3,) x, y, heading of a (4, 4) frame."""
    return np.array([frame[0, 3], frame[1, 3], float(matrix_heading(frame[:3, :3]))])


def mid_pose(feet: dict[str, np.ndarray], down: dict[str, bool]) -> np.ndarray:
    """(3,) planar mid-frame of the standing feet (both when none or both stand)."""
    sides = [s for s in SIDES if down[s]] or list(SIDES)
    poses = [planar(feet[s]) for s in sides]
    if len(poses) == 1:
        return poses[0]
    yaw = np.arctan2(np.mean([np.sin(p[2]) for p in poses]), np.mean([np.cos(p[2]) for p in poses]))
    return np.array([np.mean([p[0] for p in poses]), np.mean([p[1] for p in poses]), yaw])


def anchor_between(
    motion_feet: dict[str, np.ndarray], sim_feet: dict[str, np.ndarray], down: dict[str, bool]
) -> Anchor:
    """The anchor putting the motion's standing feet on the simulated ones."""
    m, s = mid_pose(motion_feet, down), mid_pose(sim_feet, down)
    offset = relative(m, np.zeros(3))  # the motion's origin seen from its mid-frame
    return Anchor(compose(s, offset))


def clamp_to_polygon(point: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """(2,) ``point`` if inside the convex counter-clockwise ``polygon`` (K, 2), else its nearest point."""
    edges = np.roll(polygon, -1, axis=0) - polygon
    outward = np.column_stack([edges[:, 1], -edges[:, 0]])
    if np.all(np.einsum("kd,kd->k", point[None] - polygon, outward) <= 0):
        return point
    best, best_d = point, np.inf
    for a, e in zip(polygon, edges, strict=True):
        u = np.clip(np.dot(point - a, e) / np.dot(e, e), 0.0, 1.0)
        candidate = a + u * e
        d = float(np.linalg.norm(point - candidate))
        if d < best_d:
            best, best_d = candidate, d
    return best


def _shrunk(polygon: np.ndarray, share: float) -> np.ndarray:
    """(K, 2) ``polygon`` scaled by ``share`` about its vertex mean (still convex, same order)."""
    centre = polygon.mean(axis=0)
    return centre + share * (polygon - centre)


def vertical_reference(height: np.ndarray, top: float, rate: float) -> np.ndarray:
    """(n,) [m] centre-of-mass height to follow: the motion's ``height`` (n,) capped at ``top`` (no
    straight knees, no jump's rise), moved with at most ``VERTICAL_ACCEL`` up or down: the feet
    push the body up and let it fall, but a crouch's rebound or a stop at the cap asked faster
    would lift them off the floor."""
    if len(height) < 2:
        return np.minimum(height, top)
    limits = JointLimits(
        ("com_z",), np.zeros(1), np.full(1, top), np.full(1, VERTICAL_SPEED), np.full(1, VERTICAL_ACCEL)
    )
    # smoothed first: the limit follows a quick reversal (a crouch, then the rise to a jump's
    # take-off) late and overshoots it, the body sinking below the motion's crouch; on a jump's height
    # profile the smoothed reference sinks less (3.5 cm below it instead of 4.6), and the GR1 keeps its
    # balance through the composer's jump
    wanted = gaussian_filter1d(np.minimum(height, top), VERTICAL_SMOOTHING_S * rate, mode="nearest")
    return limit_trajectory(wanted[:, None], rate, limits)[:, 0]


def held_while_down(feet: np.ndarray, down: np.ndarray) -> np.ndarray:
    """(n, 2, 4, 4) ``feet`` with each foot, through every run of ticks ``down`` (n, 2) schedules it
    on the floor, held flat where the run begins: a standing foot does not move (a motion's foot
    gliding on the floor, or carried through a flight the controller keeps on the floor, stays put).
    A lifted foot leaves from where it was held: the gap to the motion's foot fades out over the
    swing, which lands where the motion's does."""
    out = np.array(feet, dtype=float, copy=True)
    for k in range(out.shape[1]):
        for a, b in _runs(down[:, k]):
            if down[a, k]:
                out[a:b, k] = out[a, k]
                out[a:b, k, :3, :3] = rot_z(float(np.arctan2(out[a, k, 1, 0], out[a, k, 0, 0])))
            elif a > 0:  # a swing: from the held foot to the motion's own
                gap = out[a - 1, k, :3, 3] - np.asarray(feet)[a - 1, k, :3, 3]
                fade = 1.0 - (np.arange(a, b) - a + 1) / (b - a + 1)
                out[a:b, k, :3, 3] += fade[:, None] * gap
    return out


def _runs(values: np.ndarray) -> list[tuple[int, int]]:
    """[(start, end)) of the runs of equal values of ``values`` (n,)."""
    edges = np.flatnonzero(np.diff(np.asarray(values, dtype=int))) + 1
    bounds = [0, *edges.tolist(), len(values)]
    return list(itertools.pairwise(bounds))


def held_through(values: np.ndarray, flight: np.ndarray) -> np.ndarray:
    """(n, ...) ``values`` with every tick of ``flight`` (n,) given the last one before it (the
    legs at take-off: a flight's tucked legs cannot be followed with the feet on the floor)."""
    out = np.array(values, copy=True)
    for i in range(1, len(out)):
        if flight[i]:
            out[i] = out[i - 1]
    return out


@dataclass(frozen=True)
class StandSample:
    com: np.ndarray  # (3,) [m]
    com_velocity: np.ndarray  # (3,) [m/s]
    com_acceleration: np.ndarray  # (3,) [m/s^2]
    com_wanted: np.ndarray  # (3,) [m] the motion's own centre of mass, before balancing
    feet: dict[str, np.ndarray]  # side -> (4, 4) foot frame
    feet_velocity: dict[str, np.ndarray]  # side -> (3,) [m/s]
    standing: dict[str, bool]
    trunk: np.ndarray  # (3, 3)
    posture: dict[str, float]  # leg joint -> [rad]


class StandingPlan:
    """Ticks ``first .. last`` of ``ref``, anchored by ``anchor``, from the measured centre of mass
    ``com`` (3,) [m] moving at ``com_velocity`` (3,) [m/s] (module docstring)."""

    def __init__(
        self,
        ref: MotionReference,
        control: ControlModel,
        anchor: Anchor,
        first: int,
        last: int,
        config: PhysicsConfig,
        com: np.ndarray,
        com_velocity: np.ndarray,
    ) -> None:
        self.ref, self.control, self.config, self.first, self.last = ref, control, config, first, last
        ticks = np.arange(first, last + 1)
        self.down = ref.down[ticks].copy()  # (n, 2) the schedule, a held foot turned down
        self.legs = held_through(ref.legs[ticks], ref.flight[ticks])  # (n, L) [rad] the posture
        self.feet = held_while_down(anchor.frames(ref.feet[ticks]), self.down)  # (n, 2, 4, 4)
        self.wanted = anchor.points(ref.com[ticks])  # (n, 3)
        self.trunk = anchor.rotation() @ ref.trunk[ticks]
        dt = 1.0 / ref.rate
        self.com_z = vertical_reference(self.wanted[:, 2], control.top_height, ref.rate)
        self.com_z_velocity = np.gradient(self.com_z, dt) if len(ticks) > 1 else np.zeros(1)
        self.feet_velocity = np.gradient(self.feet[:, :, :3, 3], dt, axis=0) if len(ticks) > 1 else np.zeros((1, 2, 3))
        self._plan(0, com, com_velocity)

    def _plan(self, start: int, com: np.ndarray, com_velocity: np.ndarray) -> None:
        """The pendulum from local tick ``start`` over the next ``balance_horizon_s``, from the
        measured centre of mass (a long segment is planned again as it goes: :meth:`due`)."""
        end = min(len(self.down), start + int(round(self.config.balance_horizon_s * self.ref.rate)) + 1)
        self._window = (start, end)
        polygons = [self._polygon(self.feet[i], self.down[i]) for i in range(start, end)]
        inner = [_shrunk(p, self.config.com_support_share) for p in polygons]
        clamped = np.array([clamp_to_polygon(c[:2], p) for c, p in zip(self.wanted[start:end], inner, strict=True)])
        height = float(self.wanted[start:end, 2].mean())
        both = np.ones(2, dtype=bool)
        bounds = [self._polygon(self.feet[i], both) for i in range(start, end)]  # both feet's hull
        self.pendulum = plan_balance(
            com, com_velocity, clamped, polygons, self.ref.rate, height, self.config, bounds=bounds
        )
        self.t0 = (self.first + start) / self.ref.rate

    def due(self, t: float) -> bool:
        """Whether the pendulum plan should be made again at ``t`` (it ends before the segment does
        and half of it has passed)."""
        start, end = self._window
        passed = t * self.ref.rate - self.first - start
        return end < len(self.down) and passed >= 0.5 * (end - start)

    def replan(self, t: float, com: np.ndarray, com_velocity: np.ndarray) -> None:
        """The pendulum again from ``t``, from the measured centre of mass."""
        self._plan(self._local(t), com, com_velocity)

    def hold(self, side: str, t: float, com: np.ndarray, com_velocity: np.ndarray) -> None:
        """Keep foot ``side`` down from ``t`` until the motion puts it down again; plan again."""
        k = SIDES.index(side)
        i = self._local(t)
        end = i
        while end < len(self.down) and not self.down[end, k]:
            end += 1
        self.down[i:end, k] = True
        leg = [j for j, name in enumerate(self.ref.leg_joints) if name in self.control.legs[k].joints]
        self.legs[i:end, leg] = self.legs[i, leg]
        self.feet[i:end, k] = self.feet[i, k]
        self.feet_velocity[i:end, k] = 0.0
        self._plan(i, com, com_velocity)

    def lift_phases(self) -> list[tuple[str, float]]:
        """(side, start time [s]) of every phase where the motion lifts that foot."""
        out = []
        for k, side in enumerate(SIDES):
            up = ~self.down[:, k]
            starts = np.flatnonzero(up & ~np.concatenate([[False], up[:-1]]))
            out += [(side, (self.first + int(i)) / self.ref.rate) for i in starts]
        return sorted(out, key=lambda p: p[1])

    def _local(self, t: float) -> int:
        return int(np.clip(np.floor(t * self.ref.rate - self.first), 0, self.last - self.first))

    def _polygon(self, feet: np.ndarray, down: np.ndarray) -> np.ndarray:
        corners = []
        for i, side in enumerate(SIDES):
            if down[i]:
                rect = self.control.supports[side].zmp
                local = rect.corners() - rect.center  # the foot frame sits at the zmp centre
                corners.append(local @ feet[i, :2, :2].T + feet[i, :2, 3])
        points = np.concatenate(corners)
        try:
            hull = ConvexHull(points)
        except QhullError:
            return points[:4]
        return points[hull.vertices]

    def sample(self, t: float) -> StandSample:
        """References at execution time ``t`` [s] (linear between ticks)."""
        x = float(np.clip(t * self.ref.rate - self.first, 0.0, self.last - self.first))
        i = int(np.floor(x))
        j, a = min(i + 1, self.last - self.first), x - np.floor(x)

        def lerp(values: np.ndarray) -> np.ndarray:
            return (1 - a) * values[i] + a * values[j]

        xy, dxy, ddxy = self.pendulum.at(t - self.t0)
        com = np.array([*xy, lerp(self.com_z)])
        wanted = lerp(self.wanted)
        feet = {}
        for k, side in enumerate(SIDES):
            frame = self.feet[i, k].copy()
            frame[:3, 3] = lerp(self.feet[:, k, :3, 3])
            if not self.down[i, k]:  # a lifted foot moves with the balancing shift of the body
                frame[:2, 3] += com[:2] - wanted[:2]
            feet[side] = frame
        return StandSample(
            com=com,
            com_velocity=np.array([*dxy, lerp(self.com_z_velocity)]),
            com_acceleration=np.array([*ddxy, 0.0]),
            com_wanted=wanted,
            feet=feet,
            feet_velocity={side: lerp(self.feet_velocity[:, k]) for k, side in enumerate(SIDES)},
            standing={side: bool(self.down[i, k]) for k, side in enumerate(SIDES)},
            trunk=self.trunk[i],
            posture=dict(zip(self.ref.leg_joints, lerp(self.legs), strict=True)),
        )
