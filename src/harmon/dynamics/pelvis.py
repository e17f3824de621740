"""The pelvis moved so that the centre of mass follows a planned path, the feet where they are planned.

A shift of the pelvis comes from how the CoM follows it with the feet held (``legs.com_sensitivity``;
in a flight the feet go along, and as far as they do the CoM follows one for one), then once more from the CoM the
first shift reached. Sideways the pelvis also tilts, the side away from the shift rising, by the
angle the stance leg would lean (``lateral shift / leg length``, at most ``TILT_LIMIT``): the leg
keeps its angle to the pelvis (a humanoid's hips turn inwards only a few degrees; the GR1's 5°)
and the ankle takes up the lean, while the waist turns back so that the torso, the arms and the
head keep their orientation in the world. The legs are solved again for the planned feet (in a
flight the feet go along with the pelvis: up and down all the way, forward and sideways by a bump
that is 0 at the take-off and the touch-down, ``flight_carry``, so that they leave and reach their
plants at rest wherever the flight moved the body); a swinging leg that cannot reach its planned foot keeps
the motion's joints. Where a
leg still cannot follow (a joint limit, a straight knee), the pelvis gives up what the planted foot
would miss sideways and lowers, smoothly, by what it misses in height: a foot on the floor never
slides or lifts for the sake of the CoM. When the first shift already leaves a foot ``FAR`` off on
``GIVE_UP`` of the frames, the plan is given up (the motion's steps need moving feet).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from scipy.ndimage import gaussian_filter1d, maximum_filter1d

from harmon.dynamics.body import Body
from harmon.dynamics.contacts import runs
from harmon.dynamics.feet import FootPaths
from harmon.dynamics.legs import com_sensitivity, keep_torso, legs_of, solve_legs_in_place, torso_rotations
from harmon.dynamics.schedule import ContactSchedule
from harmon.geometry import axis_angle_to_matrix, matrix_heading, matrix_to_quat, wxyz_to_xyzw

MOVED = 1e-5  # [m] a CoM this close to its target is left as it is
PASSES = 2  # pelvis shifts: from the CoM's sensitivity, then from the CoM reached
MISSED = 0.002  # [m] a planted foot missing its plant by more makes the pelvis give way
LOST = 0.01  # [m] a swinging foot missing its path by more keeps the motion's leg
FAR = 0.03  # [m] a foot this far off its plan ...
GIVE_UP = 0.1  # [-] ... on this share of frames after the first shift: the plan is given up
TILT_LIMIT = 0.15  # [rad] largest sideways tilt of the pelvis
DIP_S = 0.15  # [s] the pelvis lowers for a short leg over this much before and after


@dataclass(frozen=True)
class Realised:
    q: np.ndarray  # (T, nq) configurations
    com: np.ndarray  # (T, 3) [m] their centre of mass
    foot_error: np.ndarray  # (T, 2) [m] planned feet the legs could not reach
    failed: str = ""  # why the plan could not be realised ("" when it was)


def centres_of_mass(body: Body, q: np.ndarray) -> np.ndarray:
    """(T, 3) [m] centre of mass of body configurations (T, nq)."""
    data = body.model.createData()
    return np.array([pin.centerOfMass(body.model, data, qt, False) for qt in q])


def _base_rotations(q: np.ndarray) -> np.ndarray:
    """(T, 3, 3) rotations of the floating base in configurations (T, nq) (xyzw quaternions)."""
    from harmon.dynamics.chain import base_placements

    return base_placements(q)[0]


def moved(body: Body, q: np.ndarray, shift: np.ndarray) -> np.ndarray:
    """(F, nq) configurations ``q`` (F, nq) with the pelvis shifted by ``shift`` (F, 3) [m] and tilted
    sideways (module doc)."""
    out = q.copy()
    out[:, :3] += shift
    rot = _base_rotations(q)
    yaw = matrix_heading(rot)
    forward = np.column_stack([np.cos(yaw), np.sin(yaw), np.zeros_like(yaw)])
    lateral = -np.sin(yaw) * shift[:, 0] + np.cos(yaw) * shift[:, 1]
    tilt = np.clip(-lateral / legs_of(body).length, -TILT_LIMIT, TILT_LIMIT)
    turned = axis_angle_to_matrix(tilt[:, None] * forward) @ rot
    out[:, 3:7] = wxyz_to_xyzw(matrix_to_quat(turned))
    return out


def _carried(
    feet: FootPaths, frames: np.ndarray, shift: np.ndarray, carry: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(F, 2, 3), (F, 2, 3, 3) the planned feet on ``frames``, moved along with the pelvis by ``carry``
    (T, 3), axis by axis (never lower than planned)."""
    pos, rot = feet.pos[frames].copy(), feet.rot[frames]
    pos += carry[frames][:, None, :] * shift[:, None, :]
    pos[..., 2] = np.maximum(pos[..., 2], feet.pos[frames][..., 2])
    return pos, rot


def _attempt(
    body: Body,
    start: np.ndarray,
    q: np.ndarray,
    shift: np.ndarray,
    feet: tuple[np.ndarray, np.ndarray],
    torso: np.ndarray,
    planted: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Configurations (F, nq) for ``shift`` from the joints of ``start``, their CoM and the feet's miss
    (the feet ``planted`` (F, 2) bool on the floor)."""
    sub = moved(body, q, shift)
    sub[:, 7:] = start[:, 7:]
    keep_torso(body, sub, torso)
    miss = solve_legs_in_place(body, sub, *feet, planted)
    return sub, centres_of_mass(body, sub), miss


def flight_carry(flight: np.ndarray) -> np.ndarray:
    """(T,) how much of the pelvis shift the feet go along with: in each flight (T,) bool a bump
    ``sin^2`` from 0 at the take-off to 1 and back to 0 at the touch-down, with no slope at either
    end, so the feet leave and reach their plants at rest however far the flight moved the pelvis."""
    out = np.zeros(len(flight))
    for start, end in runs(flight):
        u = (np.arange(start, end) - start + 1.0) / (end - start + 1.0)
        out[start:end] = np.sin(np.pi * u) ** 2
    return out


def _dip(frames: np.ndarray, short: np.ndarray, n: int, fps: float) -> np.ndarray:
    """(F,) [m] how far to lower the pelvis on ``frames`` where planted feet stay ``short`` (F,) [m]
    above their plants: the largest shortfall within ``DIP_S``, smoothed, so the pelvis sinks and
    rises again without a jolt."""
    full = np.zeros(n)
    full[frames] = np.maximum(short, 0.0)
    width = max(1, int(round(DIP_S * fps)))
    full = gaussian_filter1d(maximum_filter1d(full, 2 * width + 1), width / 2.0)
    return full[frames]


def realise(
    body: Body,
    q: np.ndarray,
    com: np.ndarray,
    target: np.ndarray,
    feet: FootPaths,
    schedule: ContactSchedule,
    fps: float,
) -> Realised:
    """Configurations from ``q`` (T, nq) whose CoM (now ``com``, (T, 3)) follows ``target`` (T, 3) with
    the feet at ``feet`` (module doc)."""
    frames = np.flatnonzero(np.abs(target - com).max(axis=1) > MOVED)
    if len(frames) == 0:
        return Realised(q, com, np.zeros((len(q), 2)))
    # in a flight the feet go along: up and down all the way, forward and sideways all but at its ends
    carry = np.stack([*(2 * [flight_carry(schedule.flight)]), schedule.flight.astype(float)], axis=1)  # (T, 3)
    base, held = q[frames], com_sensitivity(body, q[frames])
    w = carry[frames][:, :, None]  # (F, 3, 1) rows of the CoM's response carried one for one
    follow = w * np.eye(3) + (1.0 - w) * held
    torso, planted = torso_rotations(body, base), schedule.contact[frames]
    shift, sub, reached = np.zeros((len(frames), 3)), base, com[frames]
    for k in range(PASSES):
        shift = shift + np.linalg.solve(follow, (target[frames] - reached)[..., None])[..., 0]
        sub, reached, miss = _attempt(body, base, base, shift, _carried(feet, frames, shift, carry), torso, planted)
        off = float(np.mean(np.linalg.norm(miss, axis=2).max(axis=1) > FAR)) * len(frames) / len(q)
        if k == 0 and off > GIVE_UP:  # the legs cannot follow: no second try will make it consistent
            reason = f"the legs cannot follow the planned pelvis ({100 * off:.0f} % of frames with a foot {100 * FAR:.0f} cm off)"
            return Realised(q, com, np.zeros((len(q), 2)), reason)
    down = np.where(planted[:, :, None], miss, 0.0)  # (F, 2, 3)
    worst = np.take_along_axis(down, np.argmax(np.linalg.norm(down, axis=2), axis=1)[:, None, None], 1)[:, 0]
    if np.any(np.linalg.norm(worst, axis=1) > MISSED):
        shift[:, :2] -= worst[:, :2]  # the pelvis gives up what a planted foot would miss ...
        shift[:, 2] -= _dip(frames, down[:, :, 2].max(axis=1), len(q), fps)  # ... and lowers where a leg is short
        sub, reached, miss = _attempt(body, base, base, shift, _carried(feet, frames, shift, carry), torso, planted)
    sub, kept, miss = _keep_lost_swings(body, sub, base, miss, ~schedule.contact[frames])
    reached = reached if kept is None else kept
    out_q, out_com, error = q.copy(), com.copy(), np.zeros((len(q), 2))
    out_q[frames], out_com[frames], error[frames] = sub, reached, np.linalg.norm(miss, axis=2)
    return Realised(out_q, out_com, error)


def _keep_lost_swings(
    body: Body, sub: np.ndarray, base: np.ndarray, miss: np.ndarray, swinging: np.ndarray
) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """A swinging leg that cannot reach its planned foot (out by more than ``LOST``) keeps its joints
    from ``base``: its foot goes along with the pelvis instead of wherever the solver gave up (into
    the floor, behind a straight knee). Returns the configurations, their CoM (None: unchanged) and
    the feet's miss."""
    lost = swinging & (np.linalg.norm(miss, axis=2) > LOST)  # (F, 2)
    if not lost.any():
        return sub, None, miss
    sub = sub.copy()
    for side, chain in enumerate(legs_of(body).chains):
        rows = np.flatnonzero(lost[:, side])
        sub[np.ix_(rows, chain.q_index)] = base[np.ix_(rows, chain.q_index)]
    miss = np.where(lost[:, :, None], 0.0, miss)  # the plan gave way there: no longer a miss of the plan
    return sub, centres_of_mass(body, sub), miss


__all__ = ["MISSED", "MOVED", "PASSES", "TILT_LIMIT", "Realised", "centres_of_mass", "moved", "realise"]
