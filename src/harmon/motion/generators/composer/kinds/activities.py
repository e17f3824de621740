"""Records of the forceful and everyday arm activities: strikes, throws, swings, instruments, handling
objects, and rhythmic arm movements."""

from __future__ import annotations

from harmon.motion.generators.composer.kinds.record import ARM_COMMON, arms, said
from harmon.motion.generators.composer.resolve import plain
from harmon.motion.generators.composer.resolve_limbs import pick_up, strike
from harmon.motion.generators.composer.synth import activities, strikes
from harmon.motion.generators.composer.words import BOXING, INSTRUMENTS, SPORTS

HANDLING = ARM_COMMON | {"target"}
OBJECTS = "something|object|box|ball|thing|item|cup|bottle|glass|bag|stone"

PUNCH = arms(
    name="punch",
    phrases=(
        said("punch|smash|boxing|spar|karate|kickbox|kickboxing", cue="fist"),
        said("jab", cue="fist", style="jab"),
        said("hook|hook_punch", cue="fist", style="hook"),
        said("uppercut", cue="fist", style="uppercut"),
        said("strike", voice="active", cue="fist"),
        said("throw|land|deliver punch", cue="fist"),
        said("throw|land|deliver jab", cue="fist", style="jab"),
        said("throw|land|deliver hook|hook_punch", cue="fist", style="hook"),
        said("throw|land|deliver uppercut", cue="fist", style="uppercut"),
        said("hit", voice="active", cue="fist", weak=True),
        said("bang", cue="fist", weak=True),
        said("fight|shadowbox", cue="fist", style="boxing"),
    ),
    behaviour=strikes.PUNCH,
    resolve=strike,
    keeps_side=False,
    takes=frozenset({"count", "speed", "scale"}),
    directions=("forward", "up", "left", "right", "down"),
    direction="forward",
    style_words=BOXING,
    side_words=True,
    with_walking=True,
)
PUSH = arms(
    name="push",
    phrases=(said("push|press|shove", voice="active"),),
    behaviour=strikes.PUSH,
    resolve=plain,
    side="both",
)
PULL = arms(
    name="pull",
    phrases=(said("pull|drag|tug|yank|haul|heave"),),
    behaviour=strikes.PULL,
    resolve=plain,
    side="both",
)
CATCH = arms(
    name="catch",
    phrases=(said("catch"),),
    behaviour=strikes.CATCH,
    resolve=plain,
    side="both",
    side_words=True,
)
THROW = arms(
    name="throw",
    phrases=(said("throw|toss|pitch|hurl|fling|cast|lob|chuck|shoot"),),
    behaviour=strikes.THROW,
    resolve=plain,
    keeps_side=False,
    limbs=1,
    takes=frozenset({"speed"}),
    directions=("forward", "up", "down", "backward"),
    direction="forward",
    side_words=True,
)
SWING = arms(
    name="swing",
    phrases=(
        said("golf|putt", style="golf"),
        said("tennis|racket|racquet|badminton", style="tennis"),
        said("baseball|bat|cricket|hockey", style="bat"),
        said("swing club|bat|racket|racquet|golf"),
    ),
    behaviour=strikes.SWING,
    resolve=plain,
    limbs=1,
    takes=frozenset({"speed"}),
    style_words=SPORTS,
    style="golf",
    side_words=True,
)
WIPE = arms(
    name="wipe",
    phrases=(
        said("draw|write|paint|sketch|scribble|trace", target="wall"),
        said("wipe|clean|scrub|polish|dust|mop|sweep|wash|rub table|window|wall|desk"),
        said("wipe|clean|scrub|polish|dust|mop"),
        said("rub|rubbing|scour"),
    ),
    behaviour=activities.WIPE,
    resolve=plain,
    takes=HANDLING,
    side_words=True,
)
STIR = arms(
    name="stir",
    phrases=(said("stir|mix|whisk|knead|cook"),),
    behaviour=activities.STIR,
    resolve=plain,
    side_words=True,
)
PLAY = arms(
    name="play",
    phrases=(
        said(
            "play|strum|pluck guitar|violin|drum|piano|flute|trumpet|triangle|instrument|cello|bass|keyboard|harp"
            "|saxophone|trombone"
        ),
        said("guitar|violin|drum|piano|flute|trumpet|triangle|instrument|cello|drummer|guitarist|violinist|pianist"),
        said("strum", style="guitar"),
    ),
    behaviour=activities.PLAY,
    resolve=plain,
    side=None,
    keeps_side=False,
    takes=frozenset({"count", "speed", "hold"}),
    style_words=INSTRUMENTS,
    style="guitar",
    with_walking=True,
)
PICK_UP = arms(
    name="pick_up",
    phrases=(
        said(f"pick|pick_up|grab|collect|gather|take|fetch|retrieve|get {OBJECTS}|up", cue="grab"),
        said(f"lift {OBJECTS}", cue="grab"),
        said("pick_up", cue="grab"),
    ),
    behaviour=activities.PICK_UP,
    resolve=pick_up,
    takes=HANDLING,
    side_words=True,
)
PUT_DOWN = arms(
    name="put_down",
    phrases=(said("put|place|set|lay|drop down|something|object|it|box|ball|table"), said("put_down")),
    behaviour=activities.PUT_DOWN,
    resolve=plain,
    takes=HANDLING,
    side_words=True,
)
CARRY = arms(
    name="carry",
    phrases=(
        said("hold|carry|grip something|object|it|thing|item|bar|box|ball|weight|bag", cue="grab"),
        said("carry|bring|transport"),
    ),
    behaviour=activities.CARRY,
    resolve=plain,
    side="both",
    with_walking=True,
)
DRINK = arms(
    name="drink",
    phrases=(said("drink|sip|gulp|eat|bite|taste|smoke"),),
    behaviour=activities.DRINK,
    resolve=plain,
    side_words=True,
    with_walking=True,
)
PHONE = arms(
    name="phone",
    phrases=(said("phone|telephone"),),
    behaviour=activities.PHONE,
    resolve=plain,
    side_words=True,
    with_walking=True,
)
ARM_CIRCLES = arms(
    name="arm_circles",
    phrases=(
        said("draw|write|paint|sketch|scribble|trace circle", scale=0.8),
        said("circle|rotate|windmill|circling|swirl arm|hand"),
        said("arm circle"),
        said("circling|circular motion|movement"),
        said("windmill"),
    ),
    behaviour=activities.ARM_CIRCLES,
    resolve=plain,
    side="both",
    directions=("forward", "backward"),
    with_walking=True,
)
SWING_ARMS = arms(
    name="swing_arms",
    phrases=(said("move|swing|wiggle|flail arm|hand"), said("shake arm")),
    behaviour=activities.SWING_ARMS,
    resolve=plain,
    side="both",
    with_walking=True,
)
FLAP = arms(
    name="flap",
    phrases=(said("flap|wing|chicken|bird|fly"),),
    behaviour=activities.FLAP,
    resolve=plain,
    side="both",
    with_walking=True,
)
SWIM = arms(
    name="swim",
    phrases=(said("swim|breaststroke|backstroke|freestyle"),),
    behaviour=activities.SWIM,
    resolve=plain,
    side="both",
)
ROW = arms(
    name="row",
    phrases=(said("row|paddle|paddling|canoe|kayak"),),
    behaviour=activities.ROW,
    resolve=plain,
    side="both",
)
JUGGLE = arms(
    name="juggle",
    phrases=(said("juggle"),),
    behaviour=activities.JUGGLE,
    resolve=plain,
    side="both",
)
RUB = arms(
    name="rub",
    phrases=(said("rub|wash hand"),),
    behaviour=activities.RUB,
    resolve=plain,
    side="both",
)
