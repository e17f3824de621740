"""What a description asks of the head, the fingers and the body's own contacts, on the motion's timeline.

A generator that reads the description (the composer) hands these to the editing stage, so that the
offline agents pose the head and fingers from the same reading as the body. A language model still
reads the description itself, as in the paper. Contact cues name two body parts that the text brings
together (a clap, hands on the hips, a hand to the face): the retargeter's self-collision limit lets
that pair touch over that interval, and the collision check does not count it.

Head angles follow the head agent's convention (degrees): pitch + looks down, yaw + looks left,
roll + tilts toward the right shoulder. Times are seconds from the first frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

HEAD_CUES = ("nod", "shake", "look", "tilt")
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
    """A head motion: a nod, a shake, a look in a direction, a tilt."""

    kind: str  # one of HEAD_CUES
    start: float = 0.0  # [s]
    end: float = 0.0  # [s]
    direction: str | None = None  # look: left/right/up/down/around/back; tilt: left/right
    count: int | None = None  # nods or shakes
    pitch: float = 0.0  # [deg] peak, + looks down
    yaw: float = 0.0  # [deg] peak, + looks left
    roll: float = 0.0  # [deg] peak, + tilts toward the right shoulder
    phrase: str = ""  # the words it came from


@dataclass(frozen=True)
class HandCue:
    """A finger gesture of one hand or both."""

    gesture: str  # one of GESTURES ("count": counting up to ``count``; "fingers": ``count`` fingers held up)
    side: str = "right"  # "left" | "right" | "both"
    start: float = 0.0  # [s]
    end: float = 0.0  # [s]
    count: int | None = None  # fingers, for "count" and "fingers"
    phrase: str = ""


@dataclass(frozen=True)
class ContactCue:
    """Two body parts the description brings together, over an interval."""

    parts: tuple[
        str, str
    ]  # robot body parts (``harmon.robots.parts``): left_hand, right_hand, head, torso, pelvis, ...
    start: float = 0.0  # [s]
    end: float = 0.0  # [s]
    phrase: str = ""

    @property
    def key(self) -> str:
        """The pair as the collision checks name it: the two parts sorted, "left_hand/right_hand"."""
        return "/".join(sorted(self.parts))


CONTACT_MARGIN = 0.2  # [s] a contact is allowed this long before its interval starts and after it ends


def contact_frames(contacts: tuple[ContactCue, ...], frames: int, fps: float) -> dict[str, np.ndarray]:
    """Part pair ("a/b") -> (T,) bool: the frames where the description lets that pair touch."""
    t = np.arange(frames) / fps
    out: dict[str, np.ndarray] = {}
    for cue in contacts:
        inside = (t >= cue.start - CONTACT_MARGIN) & (t <= cue.end + CONTACT_MARGIN)
        out[cue.key] = out.get(cue.key, np.zeros(frames, dtype=bool)) | inside
    return out


@dataclass(frozen=True)
class MotionCues:
    """The head, hand and contact cues of one motion."""

    duration: float  # [s] of the timeline the cues are on
    head: tuple[HeadCue, ...] = ()
    hands: tuple[HandCue, ...] = ()
    contacts: tuple[ContactCue, ...] = ()
