"""Records of the whole-body postures and movements over planted feet."""

from __future__ import annotations

from harmon.motion.generators.composer.kinds.record import body, said
from harmon.motion.generators.composer.resolve import plain
from harmon.motion.generators.composer.synth import perturb, whole_body

POSTURE = frozenset({"count", "scale", "hold", "speed"})
BENDING = ("forward", "backward", "left", "right", "down", "side")
DOWN_IS_FORWARD = {"down": ("forward", 1.1)}  # "bends down": forward, a little deeper

SQUAT = body(
    name="squat",
    phrases=(said("squat|squad"),),
    behaviour=whole_body.SQUAT,
    resolve=plain,
    takes=POSTURE,
    down=True,
)
SIT = body(
    name="sit",
    phrases=(
        said("sit|seat|chair"),
        said("sit|seat|perch|settle chair|seat|bench|stool|sofa|couch|box|step"),  # one sitting, the seat named
        said("take seat"),
    ),
    behaviour=whole_body.SIT,
    resolve=plain,
    takes=POSTURE,
    down=True,
)
KNEEL = body(
    name="kneel",
    phrases=(said("go|get|come|drop|fall|sink down knee"), said("kneel|genuflect")),
    behaviour=whole_body.KNEEL,
    resolve=plain,
    takes=POSTURE,
    down=True,
)
CROUCH = body(
    name="crouch",
    phrases=(
        said("somersault|cartwheel|handstand|roll", scale=1.2),
        said("crouch|hunker|cower"),
        said("get down"),
        said("all_fours", scale=1.2),
        said("crawl", scale=1.2),
    ),
    behaviour=whole_body.CROUCH,
    resolve=plain,
    takes=POSTURE,
    down=True,
)
RISE = body(
    name="rise",
    phrases=(said("stand_up"), said("rise|arise")),
    behaviour=whole_body.RISE,
    resolve=plain,
    takes=POSTURE,
    returns_from="down",
)
BOW = body(
    name="bow",
    phrases=(said("bow|curtsy|curtsey"),),
    behaviour=whole_body.BOW,
    resolve=plain,
    takes=frozenset({"angle", "scale", "hold", "speed"}),
)
BEND = body(
    name="bend",
    phrases=(said("bend|stoop|hunch"), said("bend over|down"), said("touch toe", scale=1.25)),
    behaviour=whole_body.BEND,
    resolve=plain,
    takes=POSTURE,
    directions=BENDING,
    aliases={**DOWN_IS_FORWARD, "side": ("left", 1.0)},
)
LEAN = body(
    name="lean",
    phrases=(said("lean|incline|tilt body|torso"), said("lean")),
    behaviour=whole_body.LEAN,
    resolve=plain,
    takes=POSTURE,
    directions=BENDING,
    aliases=DOWN_IS_FORWARD,
)
TWIST = body(
    name="twist",
    phrases=(said("twist|rotate|turn torso|hip|waist|trunk|upper_body"), said("twist")),
    behaviour=whole_body.TWIST,
    resolve=plain,
    takes=POSTURE,
    directions=BENDING,
    aliases=DOWN_IS_FORWARD,
)
DODGE = body(
    name="dodge",
    phrases=(said("dodge|evade|duck|avoid"),),
    behaviour=perturb.DODGE,
    resolve=plain,
    takes=POSTURE,
    directions=BENDING,
    aliases=DOWN_IS_FORWARD,
)
SWAY = body(
    name="sway",
    phrases=(said("sway|rock|wobble|wiggle"), said("shake hip|body")),
    behaviour=whole_body.SWAY,
    resolve=plain,
    takes=POSTURE,
)
STAND = body(
    name="stand",
    phrases=(
        said("recover|regain|catch balance", weak=True),
        said("recover|steady|stabilize|stabilise", weak=True),
        said("stand|stay|remain|wait|pause|stop|halt|idle|rest|freeze|linger|pose"),
        said("hold still"),
        said("stand still"),
        said("do nothing"),
    ),
    behaviour=whole_body.STAND,
    resolve=plain,
    takes=POSTURE,
    still=True,
    calm=True,
)
IDLE = body(
    name="idle",
    behaviour=whole_body.IDLE,
    resolve=plain,
    takes=POSTURE,
    still=True,
)
BALANCE = body(
    name="balance",
    phrases=(said("balance"),),
    behaviour=whole_body.BALANCE,
    resolve=plain,
    takes=POSTURE,
)
