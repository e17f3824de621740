"""The contact schedule the filter plans over: which soles are on the floor, and which frames fly.

A sole is on the floor where the motion planted it (the IK targets' stance, from the human) or
where the robot's sole rests on the floor (``contacts.detect_contacts``). A sole that leaves the
floor for at most ``MERGE_GAP`` and comes back to the same place (within ``TOUCH_DISTANCE``) never
left it. Frames with no sole down are a flight when the centre of mass falls through them (mean
vertical acceleration below ``-FLIGHT_ACCEL``); otherwise they belong to the double support of a
step that the human's contact detection missed (a heel still rolling, a toe already pushing).
There, and wherever the stance foot changes with less than ``MIN_DOUBLE_SUPPORT`` of double
support, the soles next to the change are put down, as long as the motion holds them close to
where they stand (within ``TOUCH_HEIGHT`` of the floor and ``TOUCH_DISTANCE`` of their plant, slower
than ``TOUCH_SPEED``): the arriving sole lands a little earlier, the leaving one lifts a little later.
A sole down for less than ``MIN_CONTACT`` that the motion did not plant is not down. Frames left with
no sole down are flights too: nothing holds the body up there.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from harmon.dynamics.contacts import runs

FLIGHT_ACCEL = 4.9  # [m/s^2] a gap whose CoM falls faster than this on average is a flight (half of g)
MERGE_GAP = 0.1  # [s] a sole lifted this briefly back to the same place stayed on the floor
MIN_DOUBLE_SUPPORT = 0.1  # [s] both soles down at least this long when the stance foot changes
MIN_CONTACT = 0.1  # [s] a sole the motion did not plant is down at least this long, or not at all
TOUCH_HEIGHT = 0.02  # [m] a sole may be put down where it is this close to the floor ...
TOUCH_DISTANCE = 0.03  # [m] ... its foot this close to where it stands ...
TOUCH_SPEED = 0.15  # [m/s] ... and moving this slowly (half the speed at which a sole may land)


@dataclass(frozen=True)
class ContactSchedule:
    contact: np.ndarray  # (T, 2) bool left, right sole on the floor
    flight: np.ndarray  # (T,) bool frames of a ballistic flight
    added: np.ndarray  # (T, 2) bool contact frames the motion did not have

    @property
    def num_frames(self) -> int:
        return int(self.contact.shape[0])

    def double_support_frames(self) -> int:
        return int(np.all(self.contact, axis=1).sum())


@dataclass(frozen=True)
class _Feet:
    """What the schedule needs to know of the motion's feet."""

    pos: np.ndarray  # (T, 2, 3) [m] foot frames
    height: np.ndarray  # (T, 2) [m] lowest sole points
    speed: np.ndarray  # (T, 2) [m/s] horizontal sole speeds


def _touch(contact: np.ndarray, feet: _Feet, side: int, frames: range, run: tuple[int, int]) -> None:
    """In place: ``frames`` (walking away from the contact ``run`` of sole ``side``) put down while the
    sole stays low, slow and close to the run's plant."""
    plant = feet.pos[run[0] : run[1], side, :2].mean(axis=0)
    for t in frames:
        near = np.linalg.norm(feet.pos[t, side, :2] - plant) <= TOUCH_DISTANCE
        if not (near and feet.height[t, side] <= TOUCH_HEIGHT and feet.speed[t, side] <= TOUCH_SPEED):
            break
        contact[t, side] = True


def _run_at(contact: np.ndarray, side: int, t: int) -> tuple[int, int]:
    """The contact run of ``side`` holding frame ``t``."""
    start, end = t, t + 1
    while start > 0 and contact[start - 1, side]:
        start -= 1
    while end < len(contact) and contact[end, side]:
        end += 1
    return start, end


def _merge_short_lifts(contact: np.ndarray, feet: _Feet, side: int, fps: float) -> None:
    spans = runs(contact[:, side])
    for (_, end), (start, _) in itertools.pairwise(spans):
        close = np.linalg.norm(feet.pos[start, side, :2] - feet.pos[end - 1, side, :2]) < TOUCH_DISTANCE
        if (start - end) / fps <= MERGE_GAP and close:
            contact[end:start, side] = True


def _next_landing(contact: np.ndarray, flight: np.ndarray, side: int, end: int, frames: int) -> tuple[int, int] | None:
    """The contact run of ``side`` holding frame ``end`` or starting within ``frames`` after it, with no
    flight before it; None if there is none."""
    n = len(contact)
    for t in range(end, min(end + frames + 1, n)):
        if flight[t]:
            return None
        if contact[t, side]:
            return _run_at(contact, side, t)
    return None


def _double_support(contact: np.ndarray, flight: np.ndarray, feet: _Feet, frames: int) -> None:
    """In place on ``contact`` (T, 2): each change of stance foot gets up to ``frames`` of double support,
    centred on the change."""
    n = len(contact)
    for a in range(2):
        b = 1 - a
        for start_a, end_a in runs(contact[:, a]):
            landing = _next_landing(contact, flight, b, end_a, frames) if end_a < n else None
            if landing is None or landing[0] <= start_a:
                continue  # no other sole takes over as this one leaves
            middle = 0.5 * (landing[0] + end_a)
            lift = int(np.ceil(middle + 0.5 * frames))  # the leaving sole stays down until here ...
            land = int(np.floor(middle - 0.5 * frames))  # ... and the arriving one lands here
            _touch(contact, feet, a, range(end_a, min(lift, n)), (start_a, end_a))
            _touch(contact, feet, b, range(landing[0] - 1, max(land, 0) - 1, -1), landing)


def plan_schedule(
    stance: np.ndarray,
    detected: np.ndarray,
    com_acc_z: np.ndarray,
    pos: np.ndarray,
    soles: tuple[np.ndarray, np.ndarray],
    fps: float,
) -> ContactSchedule:
    """The schedule from the motion's stance (T, 2), the robot's detected contacts (T, 2), the vertical
    CoM acceleration (T,) [m/s^2], the foot frames (T, 2, 3) [m] and the soles' heights (T, 2) [m]
    and horizontal speeds (T, 2) [m/s]."""
    feet = _Feet(pos, *soles)
    original = np.asarray(stance, dtype=bool) | np.asarray(detected, dtype=bool)
    contact = original.copy()
    for side in range(2):
        _merge_short_lifts(contact, feet, side, fps)
    flight = np.zeros(len(contact), dtype=bool)
    for start, end in runs(~contact.any(axis=1)):
        if float(np.mean(com_acc_z[start:end])) < -FLIGHT_ACCEL:
            flight[start:end] = True
    _double_support(contact, flight, feet, max(1, int(round(MIN_DOUBLE_SUPPORT * fps))))
    shortest = max(1, int(round(MIN_CONTACT * fps)))
    for side in range(2):  # a sole down for a frame or two carries nothing: it only jolts the foot
        for start, end in runs(contact[:, side]):
            if end - start < shortest and not np.asarray(stance, dtype=bool)[start:end, side].any():
                contact[start:end, side] = False
    flight |= ~contact.any(axis=1)  # nothing holds the body up: it flies, whatever the motion says
    return ContactSchedule(contact=contact, flight=flight, added=contact & ~original)


__all__ = [
    "FLIGHT_ACCEL",
    "MERGE_GAP",
    "MIN_CONTACT",
    "MIN_DOUBLE_SUPPORT",
    "TOUCH_DISTANCE",
    "TOUCH_HEIGHT",
    "TOUCH_SPEED",
    "ContactSchedule",
    "plan_schedule",
]
