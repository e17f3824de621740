"""What a description asks of the head and the fingers, on the motion's timeline.

A generator that reads the description (the composer) hands these to the editing stage, so that the
offline agents pose the head and fingers from the same reading as the body. A language model still
reads the description itself, as in the paper.

Head angles follow the head agent's convention (degrees): pitch + looks down, yaw + looks left,
roll + tilts toward the right shoulder. Times are seconds from the first frame.
"""

from __future__ import annotations

from dataclasses import dataclass

HEAD_CUES = ("nod", "shake", "look", "tilt", "circle", "bow")
GESTURES = (
    "thumbs_up",
    "thumbs_down",
    "fist",
    "v_sign",
    "point",
    "ok",
    "open",
    "grab",
    "count",
    "fingers",
    "handshake",
)


@dataclass(frozen=True)
class HeadCue:
    """A head motion: a nod, a shake, a look in a direction, a tilt, circles of the head, bows of it.

    Cues that overlap in time add up (a nod while looking left nods about the look)."""

    kind: str  # one of HEAD_CUES
    start: float = 0.0  # [s]
    end: float = 0.0  # [s]
    direction: str | None = None  # look: left/right/up/down/around/back; tilt: left/right
    count: int | None = None  # nods, shakes, circles or bows
    pitch: float = 0.0  # [deg] peak, + looks down
    yaw: float = 0.0  # [deg] peak, + looks left
    roll: float = 0.0  # [deg] peak, + tilts toward the right shoulder
    phrase: str = ""  # the words it came from
    refs: tuple[int, ...] = ()  # the phrases of the text it realises (indices into the plan's reading)


@dataclass(frozen=True)
class HandCue:
    """A finger gesture of one hand or both."""

    gesture: str  # one of GESTURES ("count": counting up to ``count``; "fingers": ``count`` fingers held up)
    side: str = "right"  # "left" | "right" | "both"
    start: float = 0.0  # [s]
    end: float = 0.0  # [s]
    count: int | None = None  # fingers, for "count" and "fingers"
    phrase: str = ""
    refs: tuple[int, ...] = ()  # the phrases of the text it realises (indices into the plan's reading)


@dataclass(frozen=True)
class MotionCues:
    """The head and hand cues of one motion."""

    duration: float  # [s] of the timeline the cues are on
    head: tuple[HeadCue, ...] = ()
    hands: tuple[HandCue, ...] = ()
