"""Records of the head cues (nod, shake, look, tilt) and finger gestures, kept for the editing stage.

Head cues are also shown by the composer's neck; finger gestures have no joints on the 22-joint
body: the editing stage poses the robot's fingers from them (``harmon.agents.offline.fingers``).
"""

from __future__ import annotations

from harmon.motion.generators.composer.kinds.record import hand, head, said
from harmon.motion.generators.composer.resolve_cues import finger_cue, head_cue, look, tilt
from harmon.motion.generators.composer.synth import head as neck

NOD = head(name="nod", phrases=(said("nod"), said("bob head")), behaviour=neck.NOD, resolve=head_cue)
SHAKE = head(name="shake", phrases=(said("shake head"), said("shake no")), behaviour=neck.SHAKE, resolve=head_cue)
LOOK = head(
    name="look",
    phrases=(
        said("turn head"),
        said("rotate head"),
        said("move head"),
        said("look|gaze|glance|stare|peek|peer|watch"),
        said("look around", direction="around"),
        said("look over shoulder", direction="back"),
        said("look behind", direction="back"),
        said("lower|drop|hang head", direction="down"),
        said("raise|lift head", direction="up"),
    ),
    behaviour=neck.LOOK_TO,
    resolve=look,
)
CIRCLE = head(
    name="circle",
    phrases=(
        said("roll head|neck"),
        said("circle|rotate|swirl|turn head|neck circle"),
        said("circle head|neck"),
        said("head|neck roll|circle|rotation"),
    ),
    behaviour=neck.CIRCLE_HEAD,
    resolve=head_cue,
)
BOW = head(name="bow", phrases=(said("bow head"), said("bow chin")), behaviour=neck.BOW_HEAD, resolve=head_cue)
TILT = head(
    name="tilt",
    phrases=(said("tilt|cock|incline|tip head"), said("tilt")),
    behaviour=neck.TILT_TO,
    resolve=tilt,
)

THUMBS_UP = hand(name="thumbs_up", phrases=(said("thumbs_up", show=True),), resolve=finger_cue)
THUMBS_DOWN = hand(name="thumbs_down", phrases=(said("thumbs_down", show=True),), resolve=finger_cue)
FIST = hand(name="fist", phrases=(said("fist", show=True),), resolve=finger_cue)
V_SIGN = hand(name="v_sign", phrases=(said("v_sign", show=True),), resolve=finger_cue)
OK = hand(name="ok", phrases=(said("ok_sign", show=True),), resolve=finger_cue)
OPEN = hand(
    name="open",
    phrases=(said("open|spread hand|palm|finger", show=True), said("show palm|hand", show=True)),
    resolve=finger_cue,
)
GRAB = hand(name="grab", phrases=(said("grab|grasp|grip|clutch|seize"),), resolve=finger_cue)
COUNT = hand(
    name="count",
    phrases=(said("count finger", show=True), said("count", show=True)),
    resolve=finger_cue,
    takes=frozenset({"count"}),
)  # counting up on the fingers (to ``count``)
FINGERS = hand(
    name="fingers",
    phrases=(said("show finger", show=True), said("hold|raise|lift|stick up finger", show=True)),
    resolve=finger_cue,
    takes=frozenset({"count"}),
)  # ``count`` fingers held up
POINT = hand(name="point", phrases=(said("index finger"),), resolve=finger_cue)
HANDSHAKE = hand(name="handshake", resolve=finger_cue)  # the hand of a handshake (a cue of the arm action)
