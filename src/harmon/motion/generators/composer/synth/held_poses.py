"""Held arm poses: cross the arms, hands on a body part, shrug, stretch, hug, handshake."""

from __future__ import annotations

import numpy as np

from harmon.geometry import unit
from harmon.motion.generators.composer.plan import Action
from harmon.motion.generators.composer.synth.arm_poses import mirror
from harmon.motion.generators.composer.synth.armkit import gesture, hold_keys, limbs, named, tempo
from harmon.motion.generators.composer.synth.behaviour import Behaviour, Context
from harmon.motion.generators.composer.synth.buffer import PoseBuffer
from harmon.motion.generators.composer.synth.gestures import HOLD
from harmon.motion.generators.composer.synth.reach import LANDMARKS, reach, reach_landmark
from harmon.motion.generators.composer.synth.timing import envelope, keys
from harmon.motion.generators.composer.words import BOTH_HANDS_TARGETS, TARGET_ALIASES


def _held(a: Action, rise: float = 0.8, fall: float = 0.75) -> float:
    return (rise + fall) * tempo(a) + (a.hold if a.hold is not None else HOLD)


def _holdable(a: Action) -> bool:
    return a.hold is None


def _cross_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    s = buf.body.height / 1.72
    left = reach(buf.body, 0, np.array([0.19, -0.11, -0.06]) * s, np.array([0.0, 0.6, -1.0]))
    right = reach(buf.body, 1, np.array([0.2, 0.11, -0.02]) * s, np.array([0.0, -0.6, -1.0]))
    for side, pose in ((0, left), (1, right)):
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, 0.8 * k, 0.7 * k))


RAISED_MARKS = frozenset({"head", "head_top", "forehead", "ear"})  # marks a hand reaches with the elbow raised
VIA = (0.32, 0.12, 0.12)  # [m] chest-frame wrist point a raised mark is reached through (reference body)
VIA_POLE = np.array([0.0, 0.3, -1.0])  # elbow down on the way


def _hands_on_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    name = TARGET_ALIASES.get(a.target or "hips", a.target or "hips")
    name = name if name in LANDMARKS else "hips"
    default = "both" if name in BOTH_HANDS_TARGETS else "right"
    arms = limbs(a, default)
    w = envelope(buf.t, a.start, a.end, 0.8 * k, 0.7 * k)
    if name == "knees":
        buf.add_trunk(w, pitch=28.0)
        buf.add_pelvis(w, dz=-0.1, dx=-0.06, pitch=20.0)
    for side in arms:
        offset = None
        if name == "head" and len(arms) == 1:
            offset = mirror(np.array([0.0, -0.02, 0.02]), side)
        pose = reach_landmark(buf.body, side, name, offset)
        keys_ = hold_keys(a.start, a.end, pose, 0.8 * k, 0.7 * k)
        if name in RAISED_MARKS:  # up by way of the front, elbow down, then out to the mark
            via = reach(buf.body, side, mirror(np.array(VIA) * buf.body.height / 1.72, side), mirror(VIA_POLE, side))
            keys_ = [(a.start + 0.45 * (keys_[0][0] - a.start), via), *keys_]
        gesture(buf, side, a.start, a.end, keys_)
    if name in ("face", "eyes") and len(arms) == 2:
        buf.neck[:, 1] += np.deg2rad(10.0) * w  # the head bows into the hands


def _shrug_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    span = a.duration
    times = [a.start, a.start + 0.3 * span, a.start + 0.62 * span, a.end]
    lift = np.deg2rad(keys(buf.t, times, [0.0, 22.0, 22.0, 0.0]))
    buf.collar += lift[None]
    open_palm = {s: (mirror(unit((0.12, 0.3, -1.0)), s), mirror(unit((0.75, 0.6, 0.0)), s)) for s in (0, 1)}
    for side in limbs(a, "both"):
        gesture(buf, side, a.start, a.end, [(times[1], open_palm[side]), (times[2], open_palm[side])])
    buf.neck[:, 0] += np.deg2rad(6.0) * envelope(buf.t, a.start, a.end, 0.3 * span)


def _stretch_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    span = a.duration
    w = envelope(buf.t, a.start, a.end, 0.35 * span, 0.3 * span)
    if a.direction in ("side", "left", "right") and a.side != "both":
        lean = 18.0 if a.direction == "right" else -18.0
        buf.add_trunk(w, roll=lean)
        side = 0 if a.direction == "right" else 1
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, named("up", side), 0.35 * span, 0.3 * span))
        return
    if a.direction == "side":
        for side in (0, 1):
            gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, named("side", side), 0.8 * k, 0.7 * k))
        return
    buf.add_trunk(w, pitch=-8.0)
    buf.collar += np.deg2rad(10.0) * w[None]
    for side in limbs(a, "both"):
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, named("up", side), 0.35 * span, 0.3 * span))


def _hug_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    for side in (0, 1):
        pose = (mirror(unit((0.8, 0.55, 0.05)), side), mirror(unit((0.35, -0.93, 0.0)), side))
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, 0.8 * k, 0.7 * k))


def _handshake_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    k = tempo(a)
    side = limbs(a)[0]
    s = buf.body.height / 1.72
    base = np.array([0.42, 0.14, -0.2]) * s
    rise, fall = 0.8 * k, 0.7 * k
    ks = [(a.start + rise, reach(buf.body, side, mirror(base, side), mirror(np.array([0.0, 0.3, -1.0]), side)))]
    n = 3
    for j in range(2 * n):
        dz = 0.035 if j % 2 == 0 else -0.035
        tk = a.start + rise + (j + 1) * (a.duration - rise - fall) / (2 * n + 1)
        ks.append(
            (tk, reach(buf.body, side, mirror(base + [0, 0, dz], side), mirror(np.array([0.0, 0.3, -1.0]), side)))
        )
    gesture(buf, side, a.start, a.end, ks)


PALMS = 0.05  # [m] each wrist from the middle when the hands are held together (palm to palm)


def _together_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    """Both wrists meet in front of the body: at the chest (the default), the belly ("down") or
    above the head ("up")."""
    k = tempo(a)
    s = buf.body.height / 1.72
    height = {"up": 0.62, "down": -0.2}.get(a.direction or "", -0.06)
    ahead = 0.2 if a.direction == "up" else 0.3
    pole = np.array([-0.2, 0.8, 0.3]) if a.direction == "up" else np.array([-0.3, 0.7, -1.0])
    for side in (0, 1):
        target = mirror(np.array([ahead, PALMS, height]) * s, side)
        pose = reach(buf.body, side, target, mirror(pole, side))
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, pose, 0.8 * k, 0.7 * k))


def _bent_apply(a: Action, buf: PoseBuffer, ctx: Context) -> None:
    """The elbows bent at a right angle, forearms ahead, for as long as the action lasts."""
    k = tempo(a)
    for side in limbs(a, "both"):
        gesture(buf, side, a.start, a.end, hold_keys(a.start, a.end, named("bent", side), 0.5 * k, 0.5 * k))


CROSS_ARMS = Behaviour(_held, _cross_apply, flexible=_holdable, min_duration=1.0)
HANDS_TOGETHER = Behaviour(_held, _together_apply, flexible=_holdable, min_duration=1.0)
BENT_ARMS = Behaviour(_held, _bent_apply, flexible=lambda a: True, min_duration=0.8)
HANDS_ON = Behaviour(_held, _hands_on_apply, flexible=_holdable, min_duration=1.0)
SHRUG = Behaviour(lambda a: 1.6 * tempo(a), _shrug_apply, min_duration=0.8)
STRETCH = Behaviour(lambda a: _held(a, 1.0, 0.9), _stretch_apply, flexible=_holdable, min_duration=1.2)
HUG = Behaviour(_held, _hug_apply, flexible=_holdable, min_duration=1.0)
HANDSHAKE = Behaviour(lambda a: 2.6 * tempo(a), _handshake_apply, min_duration=1.2)
