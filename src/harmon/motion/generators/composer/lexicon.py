"""The composer's vocabulary: action phrases, modifiers, spelling fixes, number words.

Action patterns are lemma sequences; consecutive words of a pattern may be up to ``GAP`` words
apart ("shakes his head" matches "shake head"). A pattern's kind is a body action (see
``FAMILY``), a head cue (``head:nod``) or a finger gesture (``hand:fist``).
"""

from __future__ import annotations

from functools import lru_cache

from harmon.motion.generators.composer.words import (  # noqa: F401  (re-exported: lexicon is the vocabulary)
    ARM_WORDS,
    BODY_PARTS,
    COUNT_NOUNS,
    COUNT_WORDS,
    DIRECTIONS,
    DISTANCE_UNITS,
    FILLER,
    INTENSIFIERS,
    IRREGULAR,
    LEG_WORDS,
    NEGATIONS,
    NOUNS,
    NUMBER_WORDS,
    PHRASES,
    SECONDS,
    SEQUENCE_WORDS,
    SIDES,
    SIMULTANEOUS_WORDS,
    SIZES,
    SPEEDS,
    STEP_NOUNS,
    STOPWORDS,
    TARGET_ALIASES,
    TYPOS,
)

GAP = 4  # words allowed between consecutive pattern words

# kind -> family: travel moves the whole body over the floor; legs/body act over planted feet;
# arms move only the arms; head and hand cues are kept for the editing stage.
FAMILY: dict[str, str] = {
    **dict.fromkeys(("walk", "jog", "run", "turn", "pushed", "stumble", "jump", "dance"), "travel"),
    **dict.fromkeys(("kick", "lift_leg", "lunge", "step_in_place", "stomp"), "legs"),
    **dict.fromkeys(
        (
            "squat",
            "sit",
            "kneel",
            "crouch",
            "rise",
            "bow",
            "bend",
            "lean",
            "twist",
            "sway",
            "stand",
            "idle",
            "balance",
            "dodge",
        ),
        "body",
    ),
    **dict.fromkeys(
        (
            "wave",
            "raise",
            "spread",
            "cheer",
            "lower",
            "point",
            "reach",
            "show_hand",
            "high_five",
            "clap",
            "salute",
            "punch",
            "push",
            "pull",
            "catch",
            "throw",
            "swing",
            "cross_arms",
            "hands_on",
            "shrug",
            "stretch",
            "hug",
            "handshake",
            "wipe",
            "stir",
            "play",
            "pick_up",
            "put_down",
            "drink",
            "phone",
            "arm_circles",
            "flap",
            "swim",
            "row",
            "juggle",
            "carry",
            "swing_arms",
            "rub",
        ),
        "arms",
    ),
}
HEAD_KINDS = ("nod", "shake", "look", "tilt")
HAND_GESTURES = ("thumbs_up", "thumbs_down", "fist", "v_sign", "point", "ok", "open", "grab", "count", "handshake")

# (pattern, kind, fixed parameters). Longer patterns win over shorter ones.
PATTERNS: list[tuple[str, str, dict]] = [
    # --- head ---
    ("nod", "head:nod", {}),
    ("shake head", "head:shake", {}),
    ("shake no", "head:shake", {}),
    ("turn head", "head:look", {}),
    ("rotate head", "head:look", {}),
    ("move head", "head:look", {}),
    ("look|gaze|glance|stare|peek|peer|watch", "head:look", {}),
    ("look around", "head:look", {"direction": "around"}),
    ("look over shoulder", "head:look", {"direction": "back"}),
    ("look behind", "head:look", {"direction": "back"}),
    ("tilt|cock|incline|tip head", "head:tilt", {}),
    ("tilt", "head:tilt", {}),
    ("bow|lower|drop|hang head", "head:look", {"direction": "down"}),
    ("raise|lift head", "head:look", {"direction": "up"}),
    # --- fingers ---
    ("thumbs_up", "hand:thumbs_up", {"show": True}),
    ("thumbs_down", "hand:thumbs_down", {"show": True}),
    ("fist", "hand:fist", {"show": True}),
    ("v_sign", "hand:v_sign", {"show": True}),
    ("ok_sign", "hand:ok", {"show": True}),
    ("open|spread hand|palm|finger", "hand:open", {"show": True}),
    ("show palm|hand", "hand:open", {"show": True}),
    ("grab|grasp|grip|clutch|seize", "hand:grab", {}),
    ("count finger", "hand:count", {"show": True}),
    ("count", "hand:count", {"show": True}),
    ("show finger", "hand:count", {"show": True}),
    ("index finger", "hand:point", {}),
    ("shake hand", "handshake", {"cue": "handshake"}),
    ("handshake", "handshake", {"cue": "handshake"}),
    # --- travel ---
    ("walk|stroll|wander|stride|pace|amble|saunter|trudge|hike|proceed|advance|promenade|strut|tread", "walk", {}),
    ("travel", "walk", {"weak": True}),
    ("go|move|come", "walk", {"weak": True}),
    ("walk|go|move|step on|in spot|place", "step_in_place", {}),
    ("step|pace|sidestep|shuffle|slide|shift", "walk", {"stepping": True}),
    ("sidestep", "walk", {"stepping": True, "direction": "side"}),
    ("take step", "walk", {"stepping": True}),
    ("tiptoe|sneak|creep|prowl|tip_toe", "walk", {"style": "sneak"}),
    ("limp|hobble|stagger|totter|waddle", "walk", {"speed": 0.7}),
    ("march", "walk", {"style": "march"}),
    ("climb|ascend|descend|stair|staircase|ladder|step_up", "walk", {"style": "climb"}),
    ("back up", "walk", {"direction": "backward"}),
    ("retreat|reverse|backpedal", "walk", {"direction": "backward"}),
    ("return", "walk", {"direction": "backward", "weak": True}),
    ("jog|trot|skip|jogging", "jog", {}),
    ("run|sprint|dash|race|rush|hurry|flee|sprinting", "run", {}),
    ("jog|run on|in spot|place", "step_in_place", {"style": "jog"}),
    ("march on|in spot|place", "step_in_place", {"style": "march"}),
    ("high knee", "step_in_place", {"style": "knee"}),
    ("turn|rotate|pivot|revolve|veer", "turn", {}),
    ("turn around", "turn", {"direction": "around"}),
    ("turn back", "turn", {"direction": "around"}),
    ("about_face", "turn", {"direction": "around"}),
    ("face", "turn", {"weak": True}),
    ("spin|twirl|pirouette|whirl", "turn", {"style": "spin", "angle_abs": 360.0}),
    ("push|shove|bump|hit|knock|nudge|jostle|perturb|disturb|strike", "pushed", {"passive": True}),
    ("receive push|shove", "pushed", {}),
    ("stumble|trip|tumble|fall|slip|misstep|totter", "stumble", {}),
    ("lose balance", "stumble", {}),
    ("recover|regain|catch balance", "stand", {"weak": True}),
    ("recover|steady|stabilize|stabilise", "stand", {"weak": True}),
    ("dodge|evade|duck|avoid", "dodge", {}),
    ("jump|leap|bounce|spring", "jump", {}),
    ("hop", "jump", {"style": "hop"}),
    ("jumping_jack", "jump", {"style": "jack"}),
    ("dance|boogie|groove|salsa|tango|disco|cha|samba|rumba|foxtrot|twist_dance", "dance", {}),
    ("waltz|walzer", "dance", {"style": "waltz"}),
    ("ballet|ballerina", "dance", {"style": "ballet"}),
    ("curve|arc", "walk", {"direction": "curve", "weak": True}),
    ("back away|off|up", "walk", {"direction": "backward"}),
    ("go|get|come|drop|fall|sink down knee", "kneel", {}),
    ("somersault|cartwheel|handstand|roll", "crouch", {"scale": 1.2}),
    (
        "hold|keep|lift|raise something|object|it|thing|them high|above|up|overhead",
        "raise",
        {"direction": "up", "cue": "grab"},
    ),
    ("hold|carry|grip something|object|it|thing|item|bar|box|ball|weight|bag", "carry", {"cue": "grab"}),
    ("touch|tap|poke it|something|object|thing", "reach", {}),
    ("draw|write|paint|sketch|scribble|trace circle", "arm_circles", {"scale": 0.8}),
    ("draw|write|paint|sketch|scribble|trace", "wipe", {"target": "wall"}),
    ("move|shake|swing|wiggle|flail arm|hand", "swing_arms", {}),
    ("frustration|frustrated|angry|annoyed|despair|confused|puzzled|dunno", "shrug", {}),
    ("shower|bathe|shampoo|comb|brush hair", "hands_on", {"target": "hair"}),
    ("shower|bathe|shampoo", "hands_on", {"target": "hair"}),
    # --- legs ---
    ("kick|punt", "kick", {}),
    ("stomp|stamp", "stomp", {}),
    ("raise|lift|bring|pull knee", "lift_leg", {"style": "knee"}),
    ("knee up", "lift_leg", {"style": "knee"}),
    ("raise|lift|extend|swing leg", "lift_leg", {"style": "leg"}),
    ("raise|lift foot", "lift_leg", {"style": "one_leg"}),
    ("stand|balance|stay|remain on one leg|foot", "lift_leg", {"style": "one_leg", "stance": True}),
    ("stand|balance|stay|remain on left|right leg|foot", "lift_leg", {"style": "one_leg", "stance": True}),
    ("one_legged", "lift_leg", {"style": "one_leg"}),
    ("flamingo", "lift_leg", {"style": "one_leg"}),
    ("lunge", "lunge", {}),
    ("fence|fencing", "lunge", {"style": "fencing", "direction": "forward"}),
    # --- whole body ---
    ("bow|curtsy|curtsey", "bow", {}),
    ("squat|squad", "squat", {}),
    ("crouch|hunker|cower", "crouch", {}),
    ("get down", "crouch", {}),
    ("all_fours", "crouch", {"scale": 1.2}),
    ("crawl", "crouch", {"scale": 1.2}),
    ("kneel|genuflect", "kneel", {}),
    ("sit|seat|chair", "sit", {}),
    ("stand_up", "rise", {}),
    ("rise|arise", "rise", {}),
    ("bend|stoop|hunch", "bend", {}),
    ("bend over|down", "bend", {}),
    ("touch toe", "bend", {"scale": 1.25}),
    ("lean|incline|tilt body|torso", "lean", {}),
    ("lean", "lean", {}),
    ("twist|rotate|turn torso|hip|waist|trunk|upper_body", "twist", {}),
    ("twist", "twist", {}),
    ("sway|rock|wobble|wiggle", "sway", {}),
    ("shake hip|body", "sway", {}),
    ("stand|stay|remain|wait|pause|stop|halt|idle|rest|freeze|linger|pose", "stand", {}),
    ("hold still", "stand", {}),
    ("stand still", "stand", {}),
    ("do nothing", "stand", {}),
    ("balance", "balance", {}),
    # --- arms ---
    ("wave|waving|beckon", "wave", {}),
    ("say hello|goodbye|bye|hi", "wave", {}),
    ("greet", "wave", {}),
    ("bye|goodbye|farewell", "wave", {"weak": True}),
    ("raise|lift|put|hold|stick|bring|extend arm|hand", "raise", {}),
    ("arm|hand up", "raise", {"direction": "up"}),
    ("raise|lift|put|hold|extend|stick|bring up", "raise", {"direction": "up", "weak": True}),
    ("raise|lift", "raise", {"weak": True}),
    ("spread|open|stretch|extend|outstretch arm", "spread", {}),
    ("arm out|outstretched|spread", "spread", {}),
    ("t_pose", "spread", {}),
    ("cheer|celebrate|rejoice|triumph|victory|hooray|hurray", "cheer", {}),
    ("lower|drop|put|bring|take arm|hand down", "lower", {}),
    ("lower|drop arm|hand", "lower", {}),
    ("take|put|bring them|it down", "lower", {}),
    ("take|put|bring them up", "raise", {"direction": "up"}),
    ("point|pointing|indicate", "point", {"cue": "point"}),
    ("reach|reach_out", "reach", {}),
    ("clap|applaud|applause", "clap", {}),
    ("salute", "salute", {}),
    ("punch|jab|uppercut|hook_punch|strike|smash|boxing|spar|karate|kickbox|kickboxing", "punch", {"cue": "fist"}),
    ("throw punch", "punch", {"cue": "fist"}),
    ("hit|strike|bang", "punch", {"cue": "fist", "weak": True}),
    ("fight|shadowbox", "punch", {"cue": "fist", "style": "boxing"}),
    ("push|press|shove", "push", {}),
    ("pull|drag|tug|yank|haul|heave", "pull", {}),
    ("throw|toss|pitch|hurl|fling|cast|lob|chuck|shoot", "throw", {}),
    ("catch", "catch", {}),
    ("cross|fold arm", "cross_arms", {}),
    ("arm cross", "cross_arms", {}),
    (
        "touch|cover|put|place|rest|hold|scratch|pat|rub|tap|grab|clutch|press|wipe|clasp|cup|stroke|hide|bury|lay hand @part",
        "hands_on",
        {},
    ),
    ("touch|cover|scratch|pat|rub|tap|clutch|hold|stroke|clasp|cup|grab|massage|wipe|hide|bury @part", "hands_on", {}),
    ("hand on|over|to @part", "hands_on", {}),
    ("akimbo", "hands_on", {"target": "hips"}),
    ("shrug", "shrug", {}),
    ("stretch|stretching|warm|exercise|workout|gymnastic|calisthenics|yoga", "stretch", {}),
    ("hug|embrace|cuddle", "hug", {}),
    ("high_five", "high_five", {}),
    ("wipe|clean|scrub|polish|dust|mop|sweep|wash|rub table|window|wall|desk", "wipe", {}),
    ("wipe|clean|scrub|polish|dust|mop", "wipe", {}),
    ("stir|mix|whisk|knead|cook", "stir", {}),
    (
        "play|strum|pluck guitar|violin|drum|piano|flute|trumpet|triangle|instrument|cello|bass|keyboard|harp|saxophone|trombone",
        "play",
        {},
    ),
    (
        "guitar|violin|drum|piano|flute|trumpet|triangle|instrument|cello|drummer|guitarist|violinist|pianist",
        "play",
        {},
    ),
    ("strum", "play", {"style": "guitar"}),
    ("golf|putt", "swing", {"style": "golf"}),
    ("tennis|racket|racquet|badminton", "swing", {"style": "tennis"}),
    ("baseball|bat|cricket|hockey", "swing", {"style": "bat"}),
    ("swing club|bat|racket|racquet|golf", "swing", {}),
    (
        "pick|lift|pick_up|grab|collect|gather|take|fetch|retrieve|get something|object|box|ball|thing|item|up|cup|bottle|glass|bag|stone",
        "pick_up",
        {"cue": "grab"},
    ),
    ("pick_up", "pick_up", {"cue": "grab"}),
    ("put|place|set|lay|drop down|something|object|it|box|ball|table", "put_down", {}),
    ("put_down", "put_down", {}),
    ("drink|sip|gulp|eat|bite|taste|smoke", "drink", {}),
    ("phone|telephone", "phone", {}),
    ("circle|rotate|windmill|circling|swirl arm|hand", "arm_circles", {}),
    ("arm circle", "arm_circles", {}),
    ("circling|circular motion|movement", "arm_circles", {}),
    ("windmill", "arm_circles", {}),
    ("flap|wing|chicken|bird|fly", "flap", {}),
    ("swim|breaststroke|backstroke|freestyle", "swim", {}),
    ("row|paddle|paddling|canoe|kayak", "row", {}),
    ("juggle", "juggle", {}),
    ("carry|bring|transport", "carry", {}),
    ("swing arm", "swing_arms", {}),
    ("rub|wash hand", "rub", {}),
    ("rub|rubbing|scour", "wipe", {}),
]


def pattern_words() -> set[str]:
    words: set[str] = set(BODY_PARTS)
    for pattern, _, _ in PATTERNS:
        for element in pattern.split():
            words.update(w for w in element.split("|") if not w.startswith("@"))
    return words


@lru_cache(maxsize=1)
def vocabulary() -> frozenset[str]:
    """Every lemma the parser gives meaning to."""
    words = pattern_words()
    words |= set(DIRECTIONS) | set(SPEEDS) | set(SIZES) | set(SIDES) | set(COUNT_WORDS) | set(NUMBER_WORDS)
    words |= ARM_WORDS | LEG_WORDS | BODY_PARTS | NOUNS | COUNT_NOUNS | STEP_NOUNS | set(DISTANCE_UNITS)
    words |= SECONDS | INTENSIFIERS | SEQUENCE_WORDS | SIMULTANEOUS_WORDS | NEGATIONS | FILLER | STOPWORDS
    words |= {"quarter", "half", "full", "complete", "whole", "entire", "degree", "hello", "goodbye", "again", "repeat"}
    words |= {"table", "window", "wall", "desk", "floor", "ground", "ball", "spot", "place", "in", "on"}
    return frozenset(words)


@lru_cache(maxsize=1)
def surface_forms() -> dict[str, str]:
    """Inflected forms of the content vocabulary -> lemma, for repairing misspellings."""
    out: dict[str, str] = {}
    for lemma in pattern_words() | set(DIRECTIONS) | set(SPEEDS) | set(SIZES) | BODY_PARTS | ARM_WORDS | LEG_WORDS:
        if len(lemma) < 4 or "_" in lemma:
            continue
        stem = lemma[:-1] if lemma.endswith("e") else lemma
        for form in (lemma, lemma + "s", lemma + "es", stem + "ing", stem + "ed"):
            out.setdefault(form, lemma)
    return out
