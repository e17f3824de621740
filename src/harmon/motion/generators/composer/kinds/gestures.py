"""Records of the communicative arm gestures and held arm poses."""

from __future__ import annotations

from harmon.motion.generators.composer.kinds.record import ARM_COMMON, arms, said
from harmon.motion.generators.composer.resolve import plain
from harmon.motion.generators.composer.resolve_limbs import hands_on, raise_arms, spread_or_raise
from harmon.motion.generators.composer.synth import gestures, held_poses
from harmon.motion.generators.composer.words import ABOVE, RAISING

POINTING = ("forward", "left", "right", "up", "down", "backward", "side")
TOWARD = frozenset({"to", "toward", "towards"})  # "up to the face": the way to the part


def _touches(lemmas: list[str], idx: list[int]) -> bool:
    """A hand on a body part, unless it goes up above it or is raised over it."""
    between = lemmas[idx[0] : idx[-1]]
    after = lemmas[idx[0] + 1 : idx[-1] + 1]  # the word after each of ``between``
    if any(w in ABOVE and nxt not in TOWARD for w, nxt in zip(between, after, strict=True)):
        return False  # "puts a hand up above the head" raises it, touches nothing; "up to the face" reaches it
    raised = any(w in RAISING for w in lemmas[max(0, idx[0] - 3) : idx[0]])
    return not ("over" in between and raised)  # "raises both hands over the head" raises them


WAVE = arms(
    name="wave",
    phrases=(
        said("wave|waving|beckon"),
        said("say hello|goodbye|bye|hi"),
        said("greet"),
        said("bye|goodbye|farewell", weak=True),
    ),
    behaviour=gestures.WAVE,
    resolve=plain,
    side_words=True,
    with_walking=True,
    lifts_arm=True,
)
RAISE = arms(
    name="raise",
    phrases=(
        said("hold|keep|lift|raise something|object|it|thing|them high|above|up|overhead", direction="up", cue="grab"),
        said("raise|lift|put|hold|stick|bring|extend arm|hand"),
        said("arm|hand up", direction="up"),
        said("raise|lift|put|hold|extend|stick|bring up", direction="up", weak=True),
        said("raise|lift", weak=True),
        said("take|put|bring them up", direction="up"),
    ),
    behaviour=gestures.RAISE,
    resolve=raise_arms,
    directions=("up", "forward", "side", "left_and_right", "down"),
    direction="up",
    side_words=True,
    with_walking=True,
    held=True,
)
SPREAD = arms(
    name="spread",
    phrases=(said("spread|open|stretch|outstretch arm"), said("arm out|outstretched|spread"), said("t_pose")),
    behaviour=gestures.SPREAD,
    resolve=spread_or_raise(RAISE),
    side="both",
    side_words=True,
    with_walking=True,
    held=True,
)
CHEER = arms(
    name="cheer",
    phrases=(said("cheer|celebrate|rejoice|triumph|victory|hooray|hurray"),),
    behaviour=gestures.CHEER,
    resolve=plain,
    side="both",
    with_walking=True,
    held=True,
)
LOWER = arms(
    name="lower",
    phrases=(
        said("lower|drop|put|bring|take arm|hand down"),
        said("lower|drop arm|hand"),
        said("lower|drop them"),
        said("take|put|bring them|it down"),
    ),
    behaviour=gestures.LOWER,
    resolve=plain,
    with_walking=True,
    returns_from="held",
)
POINT = arms(
    name="point",
    phrases=(said("point|pointing|indicate", cue="point"),),
    behaviour=gestures.POINT,
    resolve=plain,
    takes=ARM_COMMON | {"target"},
    directions=POINTING,
    direction="forward",
    with_walking=True,
    held=True,
)
REACH = arms(
    name="reach",
    phrases=(said("touch|tap|poke it|something|object|thing"), said("reach|reach_out")),
    behaviour=gestures.REACH,
    resolve=plain,
    takes=ARM_COMMON | {"target"},
    directions=POINTING,
    direction="forward",
    side_words=True,
    held=True,
)
SHOW_HAND = arms(
    name="show_hand",
    behaviour=gestures.SHOW_HAND,
    resolve=plain,
    side_words=True,
    with_walking=True,
    held=True,
    yields=True,
)
HIGH_FIVE = arms(
    name="high_five",
    phrases=(said("high_five"),),
    behaviour=gestures.HIGH_FIVE,
    resolve=plain,
    side_words=True,
    with_walking=True,
)
CLAP = arms(
    name="clap",
    phrases=(said("clap|applaud|applause"),),
    behaviour=gestures.CLAP,
    resolve=plain,
    side="both",
    limbs=2,
    directions=("up",),
    side_words=True,
    with_walking=True,
)
SALUTE = arms(
    name="salute",
    phrases=(said("salute"),),
    behaviour=gestures.SALUTE,
    resolve=plain,
    side_words=True,
    with_walking=True,
)
CROSS_ARMS = arms(
    name="cross_arms",
    phrases=(said("cross|fold arm"), said("arm cross")),
    behaviour=held_poses.CROSS_ARMS,
    resolve=plain,
    side="both",
    side_words=True,
    with_walking=True,
    held=True,
)
HANDS_ON = arms(
    name="hands_on",
    phrases=(
        said("shower|bathe|shampoo|comb|brush hair", target="hair"),
        said("shower|bathe|shampoo", target="hair"),
        said(
            "touch|cover|put|place|rest|hold|scratch|pat|rub|tap|grab|clutch|press|wipe|clasp|cup|stroke|hide|bury|lay "
            "hand @part"
        ),
        said("touch|cover|scratch|pat|rub|tap|clutch|hold|stroke|clasp|cup|grab|massage|wipe|hide|bury @part"),
        said("hand on|over|to @part"),
        said("bring|raise|lift|move|reach|take|press hand|palm|finger to|toward|towards|against @part"),
        said("akimbo", target="hips"),
    ),
    behaviour=held_poses.HANDS_ON,
    resolve=hands_on,
    keeps_side=False,
    side_words=True,
    with_walking=True,
    held=True,
    accept=_touches,
)
HANDS_TOGETHER = arms(
    name="hands_together",
    phrases=(
        said("hold|put|bring|press|clasp|join|keep|place|hold hand|palm together"),
        said("hand|palm together"),
        said("clasp|join|interlock|fold hand|finger"),
        said("pray|prayer|namaste"),
    ),
    behaviour=held_poses.HANDS_TOGETHER,
    resolve=plain,
    side="both",
    limbs=2,
    takes=ARM_COMMON | {"target"},
    directions=("up", "down", "forward"),
    with_walking=True,
    held=True,
)
BENT_ARMS = arms(
    name="bent_arms",
    phrases=(
        said("arm|elbow bent|bend|bended|flexed|flex|crooked"),
        said("bent|bend|flex|crook arm|elbow"),
    ),
    behaviour=held_poses.BENT_ARMS,
    resolve=plain,
    side="both",
    with_walking=True,
    held=True,
)
SHRUG = arms(
    name="shrug",
    phrases=(said("frustration|frustrated|angry|annoyed|despair|confused|puzzled|dunno"), said("shrug")),
    behaviour=held_poses.SHRUG,
    resolve=plain,
    side="both",
    with_walking=True,
)
STRETCH = arms(
    name="stretch",
    phrases=(said("stretch|stretching|warm|exercise|workout|gymnastic|calisthenics|yoga"),),
    behaviour=held_poses.STRETCH,
    resolve=plain,
    side="both",
    directions=("side", "up", "left", "right"),
    held=True,
)
HUG = arms(
    name="hug",
    phrases=(said("hug|embrace|cuddle"),),
    behaviour=held_poses.HUG,
    resolve=plain,
    side="both",
    with_walking=True,
)
HANDSHAKE = arms(
    name="handshake",
    phrases=(said("shake hand", cue="handshake"), said("handshake", cue="handshake")),
    behaviour=held_poses.HANDSHAKE,
    resolve=plain,
    limbs=1,  # "shakes hands with someone": one hand, the right unless named
    side_words=True,
)
