"""Everyday and playful arm activities: wiping, stirring, instruments, picking up, drinking, arm circles."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harmon.geometry import unit
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.arm_poses import mirror
from harmon.motion.generators.composer.synth.armkit import fit_count, gesture, hold_keys, limbs, tempo
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.reach import reach, reach_landmark
from harmon.motion.generators.composer.synth.timing import envelope

RISE = 0.6  # [s]
FLOOR_SQUAT = 0.5  # [m] the pelvis goes down to pick something up from the floor
FLOOR_PITCH = 35.0  # [deg] the pelvis tips forward then
TRUNK_PITCH = 45.0  # [deg] and the back bends forward above it
FLOOR_REACH = (0.52, 0.24, 0.15)  # [m] left wrist on a floor object: ahead of the feet, beside it, above the floor
DOWN_POLE = (0.0, 0.5, -1.0)


def _hand(buf: PoseBuffer, side: int, xyz, pole=DOWN_POLE):
    """Arm pose putting the wrist of ``side`` at a left-side chest-frame point mirrored for that side."""
    s = buf.body.height / 1.72
    return reach(buf.body, side, mirror(np.asarray(xyz, float) * s, side), mirror(np.asarray(pole, float), side))


def _cycles(period: float, default: int):
    """Natural duration and resolver of an activity repeated ``default`` times by default."""

    def natural(action: Action) -> float:
        return 2 * RISE * tempo(action) + (action.count or default) * period * tempo(action)

    def resolve(action: Action, duration: float) -> Action:
        n, _ = fit_count(duration, 2 * RISE * tempo(action), period * tempo(action), action.count)
        return replace(action, end=action.start + duration, count=n)

    return natural, resolve


def _oscillate(a: Action, buf: PoseBuffer, side: int, points: list, period: float, pole=DOWN_POLE) -> None:
    """Cycle the wrist of ``side`` through ``points`` (left-side chest-frame) ``count`` times."""
    k = tempo(a)
    rise = RISE * k
    n, per = fit_count(a.duration, 2 * rise, period * k, a.count)
    ks = [(a.start + rise, _hand(buf, side, points[0], pole))]
    m = len(points)
    for j in range(n):
        for q in range(1, m + 1):
            ks.append((a.start + rise + j * per + q * per / m, _hand(buf, side, points[q % m], pole)))
    gesture(buf, side, a.start, a.end, ks)


def _wipe(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    high = a.target in ("window", "wall", "face", "forehead")
    z = 0.05 if high else -0.2
    side = limbs(a)[0]
    _oscillate(a, buf, side, [(0.45, 0.12, z), (0.5, -0.2, z - 0.02)], 0.9)
    if not high:
        w = envelope(buf.t, a.start, a.end, RISE)
        buf.add_trunk(w, pitch=15.0)
        buf.add_pelvis(w, dx=-0.03, pitch=8.0)


def _stir(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    side = limbs(a)[0]
    c = np.array([0.36, -0.06, -0.2])
    ring = [
        tuple(c + 0.07 * np.array([np.cos(q), np.sin(q), 0.0])) for q in np.linspace(0, 2 * np.pi, 4, endpoint=False)
    ]
    _oscillate(a, buf, side, ring, 0.9)
    other = 1 - side
    gesture(buf, other, a.start, a.end, hold_keys(a.start, a.end, _hand(buf, other, (0.3, -0.1, -0.24)), RISE, RISE))


def _instrument(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    style = a.style or "guitar"
    lead = limbs(a, "right")[0] if a.side in ("left", "right") else 1
    fret = 1 - lead
    if style == "violin":
        hold_pose = _hand(buf, fret, (0.38, 0.28, 0.12), (0.0, 0.3, -1.0))
        gesture(buf, fret, a.start, a.end, hold_keys(a.start, a.end, hold_pose, RISE, RISE))
        _oscillate(a, buf, lead, [(0.2, -0.06, 0.1), (0.34, 0.32, -0.02)], 1.2)
        buf.neck[:, 0] += np.deg2rad(-12.0 if fret == 0 else 12.0) * envelope(buf.t, a.start, a.end, RISE)
        return
    if style in ("drums", "piano"):
        z = -0.2
        for side in (0, 1):
            lo = (0.36, 0.15, z - (0.08 if style == "drums" else 0.02))
            hi = (0.34, 0.15, z + (0.1 if style == "drums" else 0.02))
            pts = [hi, lo] if side == 0 else [lo, hi]
            _oscillate(a, buf, side, pts, 0.5 if style == "drums" else 0.8)
        return
    if style in ("flute", "trumpet", "triangle"):
        for side in (0, 1):
            gesture(
                buf,
                side,
                a.start,
                a.end,
                hold_keys(
                    a.start,
                    a.end,
                    reach_landmark(buf.body, side, "mouth", mirror(np.array([0.1, 0.05, 0.0]), side)),
                    RISE,
                    RISE,
                ),
            )
        return
    hold_pose = _hand(buf, fret, (0.3, 0.36, -0.06), (0.0, 0.6, -1.0))
    gesture(buf, fret, a.start, a.end, hold_keys(a.start, a.end, hold_pose, RISE, RISE))
    _oscillate(a, buf, lead, [(0.18, 0.0, -0.14), (0.2, 0.02, -0.28)], 0.4)


def _floor_reach(buf: PoseBuffer, side: int) -> tuple[np.ndarray, np.ndarray]:
    """Arm pose putting the wrist on an object on the floor (``FLOOR_REACH``) in the low pose of a
    pick-up: the point is taken into the chest frame of that pose (pelvis ``FLOOR_SQUAT`` down and
    ``FLOOR_PITCH`` forward, the spine adding ``TRUNK_PITCH``)."""
    s = buf.body.height / 1.72
    pelvis = np.array([-0.16 * s, 0.0, buf.body.pelvis_height - FLOOR_SQUAT * s])
    total = np.deg2rad(FLOOR_PITCH + TRUNK_PITCH)
    along = np.deg2rad(FLOOR_PITCH + 0.5 * TRUNK_PITCH)  # the spine bends on the way up to the chest
    spine = float(np.linalg.norm(buf.body.in_chest("pelvis")))
    chest = pelvis + spine * np.array([np.sin(along), 0.0, np.cos(along)])
    d = mirror(np.array(FLOOR_REACH) * s, side) - chest
    x_axis = np.array([np.cos(total), 0.0, -np.sin(total)])
    z_axis = np.array([np.sin(total), 0.0, np.cos(total)])
    local = np.array([d @ x_axis, d[1], d @ z_axis])
    return reach(buf.body, side, local, mirror(np.array([0.0, 1.0, 0.2]), side))


def _pick_up(a: Action, buf: PoseBuffer, ctx: Context, put_down: bool) -> None:
    """Bend down (or reach a table), take an object and hold it; ``put_down`` the other way round."""
    span = a.duration
    down_t = (a.start + 0.2 * span, a.start + 0.55 * span)
    w = envelope(buf.t, a.start, a.start + 0.75 * span, 0.3 * span, 0.28 * span)
    low = a.target != "table"
    s = buf.body.height / 1.72
    if low:  # down to the floor: knees bent, the back bent forward, the hands beside the object
        buf.add_pelvis(w, dz=-FLOOR_SQUAT * s, dx=-0.16 * s, pitch=FLOOR_PITCH)
        buf.add_trunk(w, pitch=TRUNK_PITCH)
    else:
        buf.add_trunk(w, pitch=18.0)
    hold_t = a.start + 0.8 * span
    arms = limbs(a, "right")
    for side in arms:
        reach_pose = _floor_reach(buf, side) if low else _hand(buf, side, (0.45, 0.12, -0.28))
        carry = _hand(buf, side, (0.32, 0.2 if len(arms) == 2 else 0.1, -0.08))  # both: either side of the object
        ks = [(down_t[0], reach_pose), (down_t[1], reach_pose), (hold_t, carry)]
        if put_down:
            ks = [(a.start + 0.15 * span, carry), (down_t[1], reach_pose), (hold_t, reach_pose)]
        gesture(buf, side, a.start, a.end, ks)


def _to_face(a: Action, buf: PoseBuffer, ctx: Context, mark: str) -> None:
    """A hand to the mouth (drinking, the head tips back) or to the ear (a phone)."""
    side = limbs(a)[0]
    offset = mirror(np.array([0.02, 0.0, 0.0]), side) if mark == "mouth" else None
    pose = reach_landmark(buf.body, side, mark, offset)
    gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, 0.8, 0.7))
    if mark == "mouth":
        buf.neck[:, 1] -= np.deg2rad(12.0) * envelope(buf.t, a.start + 0.6, a.end - 0.5, 0.3)


def _circles(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    """Straight-arm circles at the sides (windmill); small ones with the arms held out."""
    k = tempo(a)
    rise = 0.6 * k
    n, per = fit_count(a.duration, 2 * rise, 1.1 * k, a.count)
    small = a.scale < 0.9
    for side in limbs(a, "both"):
        ks = []
        for j in range(n * 4 + 1):
            q = j * np.pi / 2
            if small:
                d = unit(np.array([0.0, 1.0, 0.05]) + 0.3 * np.array([np.sin(q), 0.0, -np.cos(q)]))
            else:
                d = unit((0.95 * np.sin(q), 0.35, -0.95 * np.cos(q)))
            d = mirror(d, side)
            ks.append((a.start + rise + j * per / 4, (d, d)))
        gesture(buf, side, a.start, a.end, ks)


def _flap(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    rise = 0.5 * k
    n, per = fit_count(a.duration, 2 * rise, 0.6 * k, a.count)
    for side in (0, 1):
        ks = []
        for j in range(2 * n + 1):
            z = 0.45 if j % 2 == 0 else -0.25
            ks.append(
                (
                    a.start + rise + j * per / 2,
                    (mirror(unit((0.0, 1.0, z)), side), mirror(unit((0.1, 1.0, z + 0.1)), side)),
                )
            )
        gesture(buf, side, a.start, a.end, ks)


def _swim(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    rise = 0.5 * k
    n, per = fit_count(a.duration, 2 * rise, 1.2 * k, a.count)
    for side in (0, 1):
        ks = []
        for j in range(n * 4 + 1):
            q = j * np.pi / 2 + (np.pi if side == 1 else 0.0)
            d = mirror(unit((0.9 * np.sin(q), 0.3, 0.9 * np.cos(q))), side)
            ks.append((a.start + rise + j * per / 4, (d, d)))
        gesture(buf, side, a.start, a.end, ks)
    buf.add_trunk(envelope(buf.t, a.start, a.end, rise), pitch=15.0)


def _row(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    for side in (0, 1):
        _oscillate(a, buf, side, [(0.5, 0.22, -0.08), (0.12, 0.26, -0.2)], 1.2)
    buf.add_trunk(envelope(buf.t, a.start, a.end, RISE), pitch=10.0)


def _juggle(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    for side in (0, 1):
        pts = [(0.35, 0.16, -0.12), (0.35, 0.1, 0.05)]
        _oscillate(a, buf, side, pts if side == 0 else pts[::-1], 0.6)


def _carry(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    for side in limbs(a, "both"):
        pose = _hand(buf, side, (0.3, 0.14, -0.12))
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, RISE, RISE))


def _swing_arms(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    rise = 0.4 * k
    n, per = fit_count(a.duration, 2 * rise, 1.0 * k, a.count)
    for side in limbs(a, "both"):
        ks = []
        for j in range(2 * n + 1):
            fwd = (j % 2 == 0) ^ (side == 1)
            d = mirror(unit((0.8, 0.15, -0.6) if fwd else (-0.55, 0.15, -0.8)), side)
            ks.append((a.start + rise + j * per / 2, (d, d)))
        gesture(buf, side, a.start, a.end, ks)


def _rub(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    for side in (0, 1):
        _oscillate(a, buf, side, [(0.32, 0.0, -0.12), (0.34, 0.04, -0.1)], 0.5)


_wipe_n, _wipe_r = _cycles(0.9, 4)
_stir_n, _stir_r = _cycles(0.9, 4)
_circ_n, _circ_r = _cycles(1.1, 3)
_flap_n, _flap_r = _cycles(0.6, 4)
_swim_n, _swim_r = _cycles(1.2, 3)
_row_n, _row_r = _cycles(1.2, 3)
_jug_n, _jug_r = _cycles(0.6, 5)
_arm_n, _arm_r = _cycles(1.0, 3)
_rub_n, _rub_r = _cycles(0.5, 5)


def _free(a: Action) -> bool:
    return a.count is None


WIPE = Behaviour(_wipe_n, _wipe, _wipe_r, _free, 1.5)
STIR = Behaviour(_stir_n, _stir, _stir_r, _free, 1.5)
PLAY = Behaviour(lambda a: 4.0 * tempo(a), _instrument, flexible=lambda a: True, min_duration=1.5)
PICK_UP = Behaviour(lambda a: 3.2 * tempo(a), lambda a, buf, ctx: _pick_up(a, buf, ctx, False), min_duration=1.6)
PUT_DOWN = Behaviour(lambda a: 3.0 * tempo(a), lambda a, buf, ctx: _pick_up(a, buf, ctx, True), min_duration=1.6)
DRINK = Behaviour(lambda a: 3.0 * tempo(a), lambda a, buf, ctx: _to_face(a, buf, ctx, "mouth"), min_duration=1.5)
PHONE = Behaviour(
    lambda a: 3.5 * tempo(a),
    lambda a, buf, ctx: _to_face(a, buf, ctx, "ear"),
    flexible=lambda a: True,
    min_duration=1.5,
)
ARM_CIRCLES = Behaviour(_circ_n, _circles, _circ_r, _free, 1.5)
FLAP = Behaviour(_flap_n, _flap, _flap_r, _free, 1.2)
SWIM = Behaviour(_swim_n, _swim, _swim_r, _free, 1.5)
ROW = Behaviour(_row_n, _row, _row_r, _free, 1.5)
JUGGLE = Behaviour(_jug_n, _juggle, _jug_r, _free, 1.5)
CARRY = Behaviour(lambda a: 3.0, _carry, flexible=lambda a: True, min_duration=1.0)
SWING_ARMS = Behaviour(_arm_n, _swing_arms, _arm_r, _free, 1.2)
RUB = Behaviour(_rub_n, _rub, _rub_r, _free, 1.0)
