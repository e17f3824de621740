"""Records of the kinds that move the body over the floor, and of the leg actions."""

from __future__ import annotations

from harmon.motion.generators.composer.kinds.record import legs, said, travel
from harmon.motion.generators.composer.resolve import plain
from harmon.motion.generators.composer.resolve_limbs import in_place, kick, lift_leg
from harmon.motion.generators.composer.resolve_travel import gait_path, jump, thrown, turn_on_spot
from harmon.motion.generators.composer.synth import dance, locomotion, perturb
from harmon.motion.generators.composer.synth import jump as jumping
from harmon.motion.generators.composer.synth import legs as leg_actions

GAIT = frozenset({"speed", "scale", "style", "count", "steps", "distance", "angle"})

WALK = travel(
    name="walk",
    phrases=(
        said("walk|stroll|wander|stride|pace|amble|saunter|trudge|hike|proceed|advance|promenade|strut|tread"),
        said("travel", weak=True),
        said("go|come", weak=True),
        said("move", weak=True, lateral=True),
        said("step|shuffle|slide|shift", stepping=True),
        said("sidestep", stepping=True, direction="side"),
        said("take step", stepping=True),
        said("tiptoe|sneak|creep|prowl|tip_toe", style="sneak"),
        said("limp|hobble|stagger|waddle", speed=0.7),
        said("march", style="march"),
        said("climb|ascend|descend|stair|staircase|ladder|step_up", style="climb"),
        said("back up", direction="backward"),
        said("retreat|reverse|backpedal", direction="backward"),
        said("return", direction="backward", weak=True),
        said("curve|arc", direction="curve", weak=True),
        said("back away|off", direction="backward"),
    ),
    behaviour=locomotion.WALK,
    resolve=gait_path,
    takes=GAIT,
    styles=("sneak", "march", "climb"),
    path="gait",
    plain_gait=True,
)
JOG = travel(
    name="jog",
    phrases=(said("jog|trot|skip|jogging"),),
    behaviour=locomotion.JOG,
    resolve=gait_path,
    takes=GAIT,
    path="gait",
    in_place="jog",
)
RUN = travel(
    name="run",
    phrases=(said("run|sprint|dash|race|rush|hurry|flee|sprinting"),),
    behaviour=locomotion.RUN,
    resolve=gait_path,
    takes=GAIT,
    path="gait",
    in_place="jog",
)
STEP_IN_PLACE = legs(
    name="step_in_place",
    phrases=(
        said("walk|go|move|step on|in spot|place"),
        said("jog|run on|in spot|place", style="jog"),
        said("march on|in spot|place", style="march"),
        said("high knee", style="knee"),
    ),
    behaviour=leg_actions.STEP_IN_PLACE,
    resolve=in_place,
)
TURN = travel(
    name="turn",
    phrases=(
        said("turn|rotate|pivot|revolve|veer"),
        said("turn around", direction="around"),
        said("turn back", direction="around"),
        said("about_face", direction="around"),
        said("face", weak=True),
        said("spin|twirl|pirouette|whirl", style="spin", angle_abs=360.0),
    ),
    behaviour=locomotion.TURN,
    resolve=turn_on_spot,
    path="turn",
)
PUSHED = travel(
    name="pushed",
    phrases=(
        said("push|shove|bump|hit|knock|nudge|jostle|perturb|disturb|strike", voice="passive"),
        said("receive push|shove", voice="active"),
    ),
    behaviour=perturb.PUSHED,
    resolve=thrown,
    takes=frozenset({"source"}),
    direction="backward",
    side_is_direction=True,
)
STUMBLE = travel(
    name="stumble",
    phrases=(said("stumble|trip|tumble|fall|slip|misstep|totter"), said("lose balance")),
    behaviour=perturb.STUMBLE,
    resolve=thrown,
    takes=frozenset({"source"}),
    direction="forward",
)
JUMP = travel(
    name="jump",
    phrases=(
        said("jump|leap|bounce|spring"),
        said("hop", style="hop"),
        said("jumping_jack", style="jack"),
    ),
    behaviour=jumping.JUMP,
    resolve=jump,
    limb_words=frozenset({"arm", "leg"}),
)
DANCE = travel(
    name="dance",
    phrases=(
        said("dance|boogie|groove|salsa|tango|disco|cha|samba|rumba|foxtrot|twist_dance"),
        said("waltz|walzer", style="waltz"),
        said("ballet|ballerina", style="ballet"),
    ),
    behaviour=dance.DANCE,
    resolve=plain,
    takes=frozenset({"speed", "scale", "hold"}),
)
KICK = legs(
    name="kick",
    phrases=(said("kick|punt"),),
    behaviour=leg_actions.KICK,
    resolve=kick,
    side="right",
    side_words=True,
)
STOMP = legs(
    name="stomp",
    phrases=(said("stomp|stamp"),),
    behaviour=leg_actions.STOMP,
    resolve=plain,
    takes=frozenset({"count", "speed"}),
    side_words=True,
)
LIFT_LEG = legs(
    name="lift_leg",
    phrases=(
        said("raise|lift|bring|pull knee", style="knee"),
        said("knee up", style="knee"),
        said("raise|lift|extend|swing leg", style="leg"),
        said("raise|lift foot", style="one_leg"),
        said("stand|balance|stay|remain on 1 leg|foot", style="one_leg", stance=True),  # "one" is read as 1
        said("stand|balance|stay|remain on left|right leg|foot", style="one_leg", stance=True),
        said("one_legged", style="one_leg"),
        said("flamingo", style="one_leg"),
    ),
    behaviour=leg_actions.LIFT_LEG,
    resolve=lift_leg,
    side_words=True,
)
LUNGE = legs(
    name="lunge",
    phrases=(said("lunge"), said("fence|fencing", style="fencing", direction="forward")),
    behaviour=leg_actions.LUNGE,
    resolve=plain,
    side="right",
    side_words=True,
    takes=frozenset({"scale"}),
    directions=("forward", "backward", "left", "right", "side"),
    direction="forward",
)
