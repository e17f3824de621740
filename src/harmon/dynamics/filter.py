"""The dynamics filter: a retargeted motion made dynamically consistent, its meaning kept.

1. Dynamics of the motion as it is: velocities and accelerations (``derivatives``), the wrench it
   needs (RNEA, ``wrench``), its centre of mass and ZMP.
2. The contact schedule (``schedule``): the soles the motion planted or rests on the floor, the
   double support of every step, the flights; the feet planted over it, swings retimed (``feet``).
3. A ZMP reference: where the motion's ZMP lies outside the support polygon of the planted soles
   (shrunk by ``zmp_margin``), the nearest point inside it. ZMP preview control (``preview``) on the
   cart-table model at the motion's CoM height turns the ZMP errors into a smooth horizontal CoM
   correction that starts moving ahead of each step, so the weight shifts onto the stance foot.
4. Flights made ballistic between their take-off and landing (``flight``).
5. The pelvis moved by the CoM correction (scaled by how much of the body moves with it) and the
   legs solved again for the planned feet (``legs``); a second pass removes what the first missed.
   The waist, arms and head keep their joint angles: the upper body's gesture rides on the pelvis.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from harmon.dynamics.body import Body, body_of
from harmon.dynamics.chain import UnsupportedChain, base_placements, evaluate
from harmon.dynamics.config import DynamicsConfig
from harmon.dynamics.contacts import detect_contacts, runs
from harmon.dynamics.derivatives import derivatives, velocities
from harmon.dynamics.feet import FootPaths, foot_paths
from harmon.dynamics.flight import ballistic_correction
from harmon.dynamics.harm import depth_harm, flight_harm, speed_harm
from harmon.dynamics.legs import legs_of, solve_legs
from harmon.dynamics.pelvis import MOVED, realise
from harmon.dynamics.preview import preview_gains, track
from harmon.dynamics.schedule import ContactSchedule, plan_schedule
from harmon.dynamics.standing import GRAVITY
from harmon.dynamics.support import hull, project_many
from harmon.dynamics.wrench import required_wrenches, zmp
from harmon.geometry import xyzw_to_wxyz
from harmon.robots.model import RobotModel
from harmon.robots.soles import lowest_point
from harmon.types import RobotMotion

log = logging.getLogger(__name__)

REPLANS = 3  # plans on the planned CoM's own ZMP
FOOT_MOVED = 0.001  # [m] feet planned within this of where they are keep their legs until the pelvis moves
FLOOR = 0.005  # [m] a sole this low is on the floor ...
SLIDING = 0.3  # [m/s] ... and slides faster than this (``harmon.quality.feet``)
SINKING = 0.01  # [m] a sole this far below the floor sinks into it
HARM = 0.05  # [-] a filtered motion with 5 % more of either is left as it was
ZMP_REACH = 1.0  # [m] the longest ZMP error the CoM is asked to remove
BALANCE_S = 0.8  # [s] single support this long is standing on one leg ...
SHIFT_S = 0.2  # [s] ... and the weight is over the stance foot this long before and after
EDGE_S = 0.3  # [s] the ZMP errors a motion begins and ends with: medians over this much of each end


@dataclass(frozen=True)
class Filtered:
    motion: RobotMotion
    schedule: ContactSchedule
    shift: np.ndarray  # (T, 3) [m] how far the pelvis moved
    com_before: np.ndarray  # (T, 3) [m]
    com_after: np.ndarray  # (T, 3) [m]
    foot_error: np.ndarray  # (T, 2) [m] planned feet the legs could not reach
    feet: FootPaths  # the planned feet
    skipped: str = ""  # why the motion was left as it was ("" when filtered)

    def summary(self) -> dict:
        moved = np.linalg.norm(self.shift, axis=1)
        return {
            "applied": not self.skipped,
            "left_as_it_was": self.skipped or None,
            "pelvis_shift_max_cm": float(100 * moved.max(initial=0.0)),
            "pelvis_shift_mean_cm": float(100 * moved.mean()) if len(moved) else 0.0,
            "double_support_frames": self.schedule.double_support_frames(),
            "contact_frames_added": int(self.schedule.added.any(axis=1).sum()),
            "flight_frames": int(self.schedule.flight.sum()),
            "planted_foot_error_max_cm": float(100 * self.foot_error[self.schedule.contact].max(initial=0.0)),
            "swing_foot_error_max_cm": float(100 * self.foot_error[~self.schedule.contact].max(initial=0.0)),
        }


def foot_placements(body: Body, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World positions (T, 2, 3) [m] and rotations (T, 2, 3, 3) of the left and right foot frames."""
    base = base_placements(q)
    states = [evaluate(chain, q, base) for chain in legs_of(body).chains]
    return np.stack([s.tip_pos for s in states], axis=1), np.stack([s.tip_rot for s in states], axis=1)


def _soles(robot: RobotModel, pos: np.ndarray, rot: np.ndarray, fps: float) -> tuple[np.ndarray, np.ndarray]:
    """Sole heights (T, 2) [m] and horizontal sole speeds (T, 2) [m/s] of foot frames (T, 2, 3), (T, 2, 3, 3)."""
    frames = robot.spec.foot_frames
    height = np.stack([lowest_point(robot, f, pos[:, k], rot[:, k]) for k, f in enumerate(frames)], axis=1)
    centre = pos + np.einsum("tfij,j->tfi", rot, robot.spec.sole.corners().mean(axis=0))
    speed = np.linalg.norm(np.gradient(centre[..., :2], axis=0), axis=-1) * fps if len(pos) > 1 else np.zeros((1, 2))
    return height, speed


def _sole_polygon(robot: RobotModel, feet: FootPaths, t: int, sides: np.ndarray, margin: float) -> np.ndarray:
    """(K, 2) the hull of the soles ``sides`` at frame ``t``, each shrunk by ``margin`` [m]."""
    sole = robot.spec.sole
    hl, hw = max(sole.half_length - margin, 1e-3), max(sole.half_width - margin, 1e-3)
    local = np.array([[sole.center_x + dx * hl, sole.center_y + dy * hw, 0.0] for dx in (-1, 1) for dy in (-1, 1)])
    pts = [feet.pos[t, s, :2] + (feet.rot[t, s] @ local.T).T[:, :2] for s in np.flatnonzero(sides)]
    return hull(np.concatenate(pts))


Stretch = tuple[np.ndarray, np.ndarray]  # (frames (F,), support polygon (K, 2) [m] shared by them)


def balance_support(contact: np.ndarray, fps: float) -> np.ndarray:
    """(T, 2) bool: the soles whose polygon the ZMP plan uses. Before and after standing on one leg
    for ``BALANCE_S`` or longer, the double support within ``SHIFT_S`` of it already (still) plans
    on the stance sole alone: the weight is over the stance foot before the other lifts."""
    out = contact.copy()
    single = contact.sum(axis=1) == 1
    shift = max(1, int(round(SHIFT_S * fps)))
    for start, end in runs(single):
        if (end - start) / fps < BALANCE_S:
            continue
        stance = contact[start]
        for span in (range(max(start - shift, 0), start), range(end, min(end + shift, len(contact)))):
            for t in span:
                if contact[t].all():
                    out[t] = stance
    return out


def support_stretches(
    robot: RobotModel, feet: FootPaths, schedule: ContactSchedule, margin: float, fps: float
) -> list[Stretch]:
    """The contact frames in stretches of one support polygon each (planted soles do not move), the
    soles shrunk by ``margin`` [m] (``balance_support`` says which soles count)."""
    support = balance_support(schedule.contact, fps)
    frames = np.flatnonzero(support.any(axis=1))
    if len(frames) == 0:
        return []  # no sole ever down: nothing to plan the ZMP on
    keys = [(tuple(support[t]), feet.pos[t, support[t]].tobytes()) for t in frames]
    starts = [0] + [k for k in range(1, len(frames)) if keys[k] != keys[k - 1] or frames[k] != frames[k - 1] + 1]
    out = []
    for a, b in zip(starts, [*starts[1:], len(frames)], strict=True):
        span = frames[a:b]
        out.append((span, _sole_polygon(robot, feet, int(span[0]), support[span[0]], margin)))
    return out


def zmp_errors(stretches: list[Stretch], zmp_xy: np.ndarray) -> np.ndarray:
    """(T, 2) [m] from the ZMP (T, 2) to the nearest point of each frame's support polygon (0 in flight),
    at most ``ZMP_REACH`` long: a ZMP further out says the contacts are wrong, not the CoM."""
    errors = np.zeros_like(zmp_xy)
    for span, polygon in stretches:
        errors[span] = project_many(zmp_xy[span], polygon) - zmp_xy[span]
    size = np.linalg.norm(errors, axis=1, keepdims=True)
    return errors * np.minimum(1.0, ZMP_REACH / np.maximum(size, 1e-12))


def _padded(errors: np.ndarray, frames: int, edge: int) -> np.ndarray:
    """``errors`` (T, 2) between ``frames`` copies of the median of its first and of its last ``edge``
    rows: the controller settles before frame 0 and reads on after the end what the motion ends with
    (medians, since the derivatives at a clip's ends are the least certain)."""
    first = np.median(errors[:edge], axis=0, keepdims=True)
    last = np.median(errors[-edge:], axis=0, keepdims=True)
    return np.concatenate([np.repeat(first, frames, axis=0), errors, np.repeat(last, frames, axis=0)])


def planned_com(
    com: np.ndarray, errors: np.ndarray, schedule: ContactSchedule, fps: float, config: DynamicsConfig
) -> np.ndarray:
    """(T, 3) [m] the centre of mass path: preview-controlled ZMP corrections, then ballistic flights."""
    down = schedule.contact.any(axis=1)
    height = float(np.median(com[down, 2])) if down.any() else float(np.median(com[:, 2]))
    height = round(height, 2)  # [m] to the centimetre: the gains barely change, and are cached
    preview = max(1, int(round(config.preview_s * fps)))
    gains = preview_gains(1.0 / fps, height, preview, r=config.jerk_cost)
    padded = _padded(errors, preview, max(1, int(round(EDGE_S * fps))))
    shift = track(gains, padded, start=padded[0])[preview : preview + len(errors), :, 0]  # (T, 2) [m]
    planned = com.copy()
    planned[:, :2] += shift
    return planned + ballistic_correction(planned, schedule.flight, fps)


def zmp_lever(com: np.ndarray, fps: float) -> np.ndarray:
    """(T, 1) [s^2] ``c_z / (g + c_z'')`` of the CoM path (T, 3): how far the ZMP moves per m/s^2."""
    acc = derivatives(com, fps)[1]
    return com[:, 2:3] / np.maximum(GRAVITY + acc[:, 2:3], 0.1 * GRAVITY)


def zmp_change(lever: np.ndarray, change: np.ndarray, fps: float) -> np.ndarray:
    """(T, 2) [m] how the ZMP moves when the CoM path moves by ``change`` (T, 3) and the rest of the
    motion's momentum stays: the cart-table ZMP ``c - c_z c'' / (g + c_z'')`` linearised, with the
    path's ``lever`` (``zmp_lever``)."""
    return change[:, :2] - lever * derivatives(change, fps)[1][:, :2]


def _measured_zmp(body: Body, q: np.ndarray, fps: float) -> tuple[np.ndarray, np.ndarray]:
    """(T, 3) [m] CoM and (T, 2) [m] ZMP of configurations (T, nq) (the CoM where nothing pushes up)."""
    v, a = velocities(body.model, q, fps)
    wrench, com = required_wrenches(body.model, q, v, a)
    zmp_xy = zmp(wrench, com)
    return com, np.where(np.isnan(zmp_xy), com[:, :2], zmp_xy)


def filter_motion(
    motion: RobotMotion, robot: RobotModel, stance: np.ndarray, config: DynamicsConfig | None = None
) -> Filtered:
    """``motion`` re-planned over its contact schedule; ``stance`` (T, 2) bool is the contact the motion
    was planned with (left, right; the IK targets' stance).

    The plan starts from the ZMP measured by inverse dynamics once the feet are planted, and is made
    again on that ZMP moved by the planned CoM (``zmp_change``, with the derivatives the measurement
    takes), which catches what the smoothing of those derivatives hides from the cart-table model."""
    config = config or DynamicsConfig()
    fps, body = motion.fps, body_of(robot)
    try:
        legs_of(body)
    except UnsupportedChain as exc:  # the filter's leg model does not fit this robot
        return _unfiltered(motion, f"the robot's legs do not fit the filter ({exc})")
    q = body.q(motion)
    pos, rot = foot_placements(body, q)
    height, speed = _soles(robot, pos, rot, fps)
    detected = detect_contacts(height, speed)
    pelvis_acc = derivatives(q[:, :3], fps)[1][:, 2]  # the pelvis falls with the CoM in a flight
    schedule = plan_schedule(stance, detected, pelvis_acc, pos, (height, speed), fps)
    feet = foot_paths(robot, pos, rot, height, schedule.contact, np.asarray(stance, dtype=bool) | detected, fps)
    moved = np.flatnonzero(np.abs(feet.pos - pos).max(axis=(1, 2)) > FOOT_MOVED)
    q1 = solve_legs(body, q, q[:, :3], feet, moved, schedule.contact).q  # the feet first, the pelvis where it was
    com, zmp_xy = _measured_zmp(body, q1, fps)
    stretches = support_stretches(robot, feet, schedule, config.zmp_margin, fps)
    errors = zmp_errors(stretches, zmp_xy)
    q2, reached, error = q1, com, np.zeros((len(q), 2))
    if np.abs(errors).max(initial=0.0) > MOVED or schedule.flight.any():
        target = planned_com(com, errors, schedule, fps, config)
        lever = zmp_lever(com, fps)
        for _ in range(REPLANS):  # the ZMP of the planned CoM, measured as the derivatives measure it
            moved = zmp_xy + zmp_change(lever, target - com, fps)
            errors = zmp_errors(stretches, moved)
            target = planned_com(target, errors, schedule, fps, config)
        done = realise(body, q1, com, target, feet, schedule, fps)
        q2, reached, error = done.q, done.com, done.foot_error
        if done.failed:
            log.info("dynamics filter: motion left as it was (%s)", done.failed)
            return Filtered(motion, schedule, np.zeros((len(q), 3)), com, com, error, feet, done.failed)
    harm = foot_harm(robot, body, (height, speed), q2, fps)
    if harm:
        return _left(motion, schedule, com, feet, harm)
    # a motion starts with the pelvis where it was (over the origin): everything moves with it
    offset = np.r_[q2[0, :2] - q[0, :2], 0.0]
    q2, reached = q2 - np.r_[offset, np.zeros(q2.shape[1] - 3)], reached - offset
    feet = FootPaths(feet.pos - offset, feet.rot)
    joint_pos = body.joint_pos(motion, q2)
    quat = xyzw_to_wxyz(q2[:, 3:7])  # the pelvis may have tilted
    out = robot.make_motion(fps, joint_pos, q2[:, :3], quat, text=motion.text, source=motion.source)
    harm = speed_harm(robot, motion, out)
    if harm:
        return _left(motion, schedule, com, feet, harm)
    log.debug("dynamics filter: pelvis moved by up to %.1f cm", 100 * np.abs(q2[:, :3] - q[:, :3]).max())
    return Filtered(out, schedule, q2[:, :3] - q[:, :3], com, reached, error, feet)


def _left(motion: RobotMotion, schedule: ContactSchedule, com: np.ndarray, feet: FootPaths, harm: str) -> Filtered:
    """``motion`` as it was, because filtering it would do ``harm``."""
    log.info("dynamics filter: motion left as it was (%s)", harm)
    n = motion.num_frames
    return Filtered(motion, schedule, np.zeros((n, 3)), com, com, np.zeros((n, 2)), feet, harm)


def _unfiltered(motion: RobotMotion, reason: str) -> Filtered:
    """``motion`` as it was, with the reason."""
    n = motion.num_frames
    none = ContactSchedule(np.zeros((n, 2), dtype=bool), np.zeros(n, dtype=bool), np.zeros((n, 2), dtype=bool))
    feet = FootPaths(np.zeros((n, 2, 3)), np.broadcast_to(np.eye(3), (n, 2, 3, 3)).copy())
    log.info("dynamics filter: motion left as it was (%s)", reason)
    return Filtered(motion, none, np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 2)), feet, reason)


def _foot_faults(height: np.ndarray, speed: np.ndarray) -> tuple[float, float]:
    """Shares of foot-frames with a sole sliding on the floor (within 5 mm, faster than 0.3 m/s) and
    of frames with a sole more than 1 cm into it (the feet metrics of ``harmon check``)."""
    sliding = (height < FLOOR) & (speed > SLIDING)
    return float(sliding.mean()), float(np.mean(height.min(axis=1) < -SINKING))


def foot_harm(robot: RobotModel, body: Body, soles: tuple[np.ndarray, np.ndarray], q: np.ndarray, fps: float) -> str:
    """Why the filtered configurations (T, nq) would be worse for the feet than the motion with the
    sole heights and speeds ``soles`` ((T, 2) each), or "" if they are not: the filter keeps a motion
    whose steps it cannot make consistent as it was rather than make its soles slide or sink, or break
    its flights apart (``harmon.dynamics.harm``)."""
    pos, rot = foot_placements(body, q)
    heights = _soles(robot, pos, rot, fps)
    broken = flight_harm(soles[0], heights[0]) or depth_harm(soles[0], heights[0])
    if broken:
        return broken
    before = _foot_faults(*soles)
    after = _foot_faults(*heights)
    if after[0] > before[0] + HARM:
        return (
            f"its soles would slide on {100 * after[0]:.0f} % of foot-frames instead of {100 * before[0]:.0f} %"
            " (the steps need moving feet)"
        )
    if after[1] > before[1] + HARM:
        return (
            f"its soles would sink into the floor on {100 * after[1]:.0f} % of frames instead of"
            f" {100 * before[1]:.0f} % (the legs cannot follow)"
        )
    return ""


__all__ = ["Filtered", "filter_motion", "planned_com", "support_stretches", "zmp_errors"]
