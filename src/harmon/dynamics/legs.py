"""The legs solved again under a moved pelvis, so that the feet stay where they are planned.

Each leg is the chain of leg joints from the floating base to its foot frame (``chain``; six on the
GR1), so a foot placement has as many constraints as its leg has joints: damped Gauss-Newton steps
on the foot's placement error (world position and rotation, against the chain's Jacobian), all
frames at once, warm-started from the motion's own legs, converge in a few steps for the
centimetres the filter moves the pelvis. Where a joint limit makes the placement unreachable,
position comes first (``ROTATION_WEIGHT``), and for a planted foot the heading goes before the
sole's tilt (``HEADING_WEIGHT``): it stands flat where it is planned, turned a few degrees about the
vertical, rather than centimetres away (a hip roll on its limit under a foot the motion pivots on).
Joints on a limit that a step pushes further are held.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import pinocchio as pin

from harmon.dynamics.body import Body
from harmon.dynamics.chain import Chain, ChainState, base_placements, chain_to, evaluate
from harmon.dynamics.feet import FootPaths
from harmon.geometry import matrix_to_axis_angle

ITERATIONS = 2  # Gauss-Newton steps at most
TOLERANCE = 1e-4  # [m] or [rad]: every foot this close to its target ends the iteration
DAMPING = 1e-4  # Levenberg-Marquardt damping on the leg systems [m^2]
MAX_STEP = 0.2  # [rad] largest joint step of one iteration (a straight knee makes the Jacobian singular)
ROTATION_WEIGHT = 0.3  # [m/rad] a leg that cannot reach both gives up 1 rad of the foot's orientation for 30 cm ...
HEADING_WEIGHT = 0.01  # [m/rad] ... and a planted foot 1 rad of its heading (about the vertical) for 1 cm
HELD = 1e6  # damping that holds a joint resting on a limit
POSTURE = 1e-3  # [m^2/rad^2] pull towards the joints a solve starts from (0.1 rad weighs like 3 mm)


@dataclass(frozen=True)
class Legs:
    chains: tuple[Chain, Chain]  # left, right
    mass: float  # [kg] the whole body
    rest_mass: float  # [kg] everything but the legs (it moves rigidly with the pelvis)
    waist: Chain  # pelvis to torso: turned to keep the torso's orientation when the pelvis tilts
    length: float  # [m] a leg's length, first joint to foot frame, straight


@cache
def _legs(identity: str, body: Body) -> Legs:
    group = set(body.robot.spec.groups["legs"])
    chains = tuple(chain_to(body.model, body.frame_id(f), group) for f in body.robot.spec.foot_frames)
    mass = float(sum(i.mass for i in body.model.inertias))
    torso = body.frame_id(body.robot.spec.retarget_frames["spine3"])
    waist = chain_to(body.model, torso, set(body.robot.spec.groups["waist"]))
    zero = evaluate(chains[0], pin.neutral(body.model)[None])
    length = float(np.linalg.norm(zero.tip_pos[0] - zero.joint_pos[0, 0]))
    rest = mass - float(sum(c.mass.sum() for c in chains))
    return Legs((chains[0], chains[1]), mass, rest, waist, length)


def legs_of(body: Body) -> Legs:
    return _legs(body.robot.identity, body)


def _error(state: ChainState, pos: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """(T, 6) world position and rotation error of the chain's tip against targets (T, 3), (T, 3, 3)."""
    return np.concatenate([pos - state.tip_pos, matrix_to_axis_angle(rot @ state.tip_rot.transpose(0, 2, 1))], 1)


FOOT = np.r_[np.ones(3), np.full(3, ROTATION_WEIGHT)]  # (6,) weights of a foot's position and (world) rotation
PLANTED = np.r_[
    np.ones(3), ROTATION_WEIGHT, ROTATION_WEIGHT, HEADING_WEIGHT
]  # (6,) ... of a planted foot's (heading last)
TURN = np.r_[np.zeros(3), np.ones(3)]  # (6,) the rotation alone (the torso kept upright)


def _step(
    chain: Chain,
    state: ChainState,
    angles: np.ndarray,
    error: np.ndarray,
    weight: np.ndarray,
    home: np.ndarray,
    posture: float,
) -> np.ndarray:
    """(T, k) joint angles after one damped step of every frame towards removing ``error`` (T, 6),
    weighed by ``weight`` (T, 6), drawn by ``posture`` [m^2/rad^2] towards the joints ``home`` (T, k)."""
    jac = weight[:, :, None] * state.jacobian()  # (T, 6, k)
    rhs = np.einsum("tik,ti->tk", jac, weight * error) + posture * (home - angles)
    normal = np.einsum("tik,til->tkl", jac, jac) + (DAMPING + posture) * np.eye(len(chain.q_index))
    step = np.linalg.solve(normal, rhs[..., None])[..., 0]
    blocked = ((angles <= chain.lower + 1e-9) & (step < 0)) | ((angles >= chain.upper - 1e-9) & (step > 0))
    if blocked.any():
        normal = normal + HELD * blocked[:, :, None] * np.eye(len(chain.q_index))
        step = np.linalg.solve(normal, rhs[..., None])[..., 0]
    step *= np.minimum(1.0, MAX_STEP / np.maximum(np.abs(step).max(axis=1, keepdims=True), 1e-12))
    return np.clip(angles + step, chain.lower, chain.upper)


@dataclass(frozen=True)
class LegSolution:
    q: np.ndarray  # (T, nq) configurations
    miss: np.ndarray  # (T, 2, 3) [m] where the feet are left from their targets (0 on frames not solved)
    moments: np.ndarray  # (F, 3) [kg m] the legs' mass moments (``leg_mass_moments``) on the frames solved


def _cost_of(error: np.ndarray, weight: np.ndarray) -> np.ndarray:
    return np.sum((error * weight) ** 2, axis=1)


def _cost(state: ChainState, pos: np.ndarray, rot: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """(F,) weighed squared error of the chain's tip against its targets."""
    return _cost_of(_error(state, pos, rot), weight)


def _solve_chain(
    chain: Chain, sub: np.ndarray, pos: np.ndarray, rot: np.ndarray, weights: np.ndarray = FOOT
) -> ChainState:
    """In place on ``sub`` (F, nq): the chain's joints stepped towards the targets (F, 3), (F, 3, 3), each
    frame until it is within ``TOLERANCE`` (weighed by ``weights``, (6,) or (F, 6)) or ``ITERATIONS`` are
    done; the final state."""
    base = base_placements(sub)  # the steps turn the chain's joints only: the base stays where it is
    state = evaluate(chain, sub, base)
    weights = np.broadcast_to(weights, (len(sub), 6))
    home = sub[:, chain.q_index].copy()
    active = np.arange(len(sub))
    tip_pos, body_com = state.tip_pos.copy(), state.body_com.copy()
    part = state
    for _ in range(ITERATIONS):
        error, weight = _error(part, pos[active], rot[active]), weights[active]
        going = np.abs(error * weight).max(axis=1) >= TOLERANCE
        if not going.any():
            break
        active, error, weight = active[going], error[going], weight[going]
        part = part if going.all() else part.take(going)
        before = sub[np.ix_(active, chain.q_index)]
        # every step is drawn lightly towards the starting joints, so a leg keeps its knee on the side
        # it bends to instead of swinging through straight (it costs the foot a fraction of a mm)
        after = _step(chain, part, before, error, weight, home[active], POSTURE)
        sub[np.ix_(active, chain.q_index)] = after
        moved = base[0][active], base[1][active]
        part = evaluate(chain, sub[active], moved)
        worse = _cost(part, pos[active], rot[active], weight) > _cost_of(error, weight)
        if worse.any():  # a step that overshoots (a knee swung through straight) goes half as far
            sub[np.ix_(active[worse], chain.q_index)] = 0.5 * (before[worse] + after[worse])
            part = evaluate(chain, sub[active], moved)
        tip_pos[active], body_com[active] = part.tip_pos, part.body_com
    return ChainState(state.joint_pos, state.joint_axis, tip_pos, state.tip_rot, body_com)


def keep_torso(body: Body, sub: np.ndarray, rot: np.ndarray) -> None:
    """In place on configurations ``sub`` (F, nq): the waist turned so that the torso frame has the
    world rotations ``rot`` (F, 3, 3) (its position follows the pelvis)."""
    waist = legs_of(body).waist
    _solve_chain(waist, sub, np.zeros((len(sub), 3)), rot, TURN)


def torso_rotations(body: Body, q: np.ndarray) -> np.ndarray:
    """(T, 3, 3) world rotations of the torso frame for configurations (T, nq)."""
    return evaluate(legs_of(body).waist, q).tip_rot


def foot_weights(planted: np.ndarray | None, frames: int) -> np.ndarray:
    """(F, 2, 6) weights of the feet's placement errors, ``PLANTED`` where ``planted`` (F, 2) bool
    (None: no foot planted)."""
    if planted is None:
        return np.broadcast_to(FOOT, (frames, 2, 6))
    return np.where(np.asarray(planted, dtype=bool)[:, :, None], PLANTED, FOOT)


def solve_legs_in_place(
    body: Body, sub: np.ndarray, pos: np.ndarray, rot: np.ndarray, planted: np.ndarray | None = None
) -> np.ndarray:
    """In place on configurations ``sub`` (F, nq): both legs solved for foot placements (F, 2, 3),
    (F, 2, 3, 3), the feet ``planted`` (F, 2) bool on the floor; returns (F, 2, 3) [m] where the feet
    are left from their targets."""
    miss = np.zeros((len(sub), 2, 3))
    weights = foot_weights(planted, len(sub))
    for side, chain in enumerate(legs_of(body).chains):
        state = _solve_chain(chain, sub, pos[:, side], rot[:, side], weights[:, side])
        miss[:, side] = state.tip_pos - pos[:, side]
    return miss


def solve_legs(
    body: Body,
    q: np.ndarray,
    base: np.ndarray,
    feet: FootPaths,
    frames: np.ndarray,
    planted: np.ndarray | None = None,
) -> LegSolution:
    """Configurations ``q`` (T, nq) with, on ``frames`` (indices), the base at ``base`` (T, 3) [m] and the
    legs solved (from their joints in ``q``) to put the feet at ``feet``, those ``planted`` (T, 2) bool on
    the floor."""
    out = np.array(q, dtype=float, copy=True)
    miss = np.zeros((len(q), 2, 3))
    moments = np.zeros((len(frames), 3))
    if len(frames) == 0:
        return LegSolution(out, miss, moments)
    sub = out[frames]
    sub[:, :3] = base[frames]
    weights = foot_weights(None if planted is None else planted[frames], len(frames))
    for side, chain in enumerate(legs_of(body).chains):
        pos = feet.pos[frames, side]
        state = _solve_chain(chain, sub, pos, feet.rot[frames, side], weights[:, side])
        miss[frames, side] = state.tip_pos - pos
        moments += np.einsum("k,tkd->td", chain.mass, state.body_com)
    out[frames] = sub
    return LegSolution(out, miss, moments)


def com_sensitivity(body: Body, q: np.ndarray) -> np.ndarray:
    """(T, 3, 3) how the centre of mass moves per metre the pelvis moves with both feet held, at the
    configurations (T, nq): ``I - 1/m sum_legs K J^-1 [I; 0]``, where the tip Jacobian ``J`` gives the
    legs' joint motion that keeps the foot in place and ``K`` (3, k) sums over the leg's bodies their
    mass times how each joint moves their centre of mass (``a_i x (x_j - p_i)`` for joints i up to j)."""
    legs = legs_of(body)
    out = np.broadcast_to(np.eye(3), (len(q), 3, 3)).copy()
    base = base_placements(q)
    for chain in legs.chains:
        state = evaluate(chain, q, base)
        k = len(chain.q_index)
        arms = state.body_com[:, :, None, :] - state.joint_pos[:, None, :, :]  # (T, body j, joint i, 3)
        moves = np.cross(state.joint_axis[:, None, :, :], arms) * np.tril(np.ones((k, k)))[None, :, :, None]
        weight = np.einsum("j,tjid->tdi", chain.mass, moves)  # (T, 3, k)
        jac = state.jacobian()  # (T, 6, k)
        carry = np.zeros((6, 3))
        carry[:3] = np.eye(3)  # the foot would follow the pelvis: the legs must undo it
        undo = np.linalg.solve(
            np.einsum("tik,til->tkl", jac, jac) + DAMPING * np.eye(k), np.einsum("tik,ij->tkj", jac, carry)
        )
        out -= np.einsum("tdi,tij->tdj", weight, undo) / legs.mass
    return out


def leg_mass_moments(body: Body, q: np.ndarray) -> np.ndarray:
    """(T, 3) [kg m] sum over both legs' bodies of mass times centre of mass, for configurations (T, nq)."""
    out = np.zeros((len(q), 3))
    for chain in legs_of(body).chains:
        out += np.einsum("k,tkd->td", chain.mass, evaluate(chain, q).body_com)
    return out


__all__ = [
    "LegSolution",
    "Legs",
    "com_sensitivity",
    "foot_weights",
    "keep_torso",
    "leg_mass_moments",
    "legs_of",
    "solve_legs",
    "solve_legs_in_place",
    "torso_rotations",
]
