"""Words that modify actions: body parts and places, directions, speeds, sizes, sides, units, and the
styles some actions come in (instruments, sports).

Tables are written as ``word:value`` pairs to stay readable.
"""

from __future__ import annotations


def _pairs(text: str) -> dict[str, str]:
    return dict(pair.split(":") for pair in text.split())


def _factors(text: str) -> dict[str, float]:
    return {word: float(value) for word, value in _pairs(text).items()}


# words that name an arm or a leg (for side modifiers) and other nouns that take a plural
ARM_WORDS = frozenset("hand arm fist elbow palm finger wrist thumb".split())
LEG_WORDS = frozenset("leg foot knee toe heel ankle thigh".split())
FINGER_WORDS = frozenset({"finger"})  # "two fingers" are counted, not hands
BODY_PARTS = frozenset(
    (
        "head face hip waist chest belly stomach mouth ear eye forehead chin neck shoulder knee hair nose "
        "cheek heart breast temple thigh brow sweat throat"
    ).split()
)
NOUNS = (
    ARM_WORDS
    | LEG_WORDS
    | BODY_PARTS
    | frozenset(
        (
            "step time circle meter degree second squat jump kick clap wave punch turn lap round stride pace hop "
            "bow lunge"
        ).split()
    )
)

# body-part words -> the landmark a hand goes to
TARGET_ALIASES: dict[str, str] = _pairs(
    "hip:hips waist:waist side:hips face:face eye:eyes eyes:eyes mouth:mouth lips:mouth chin:chin ear:ear "
    "ears:ear neck:neck chest:chest heart:heart breast:chest stomach:belly belly:belly tummy:belly "
    "head:head hair:head_top forehead:forehead shoulder:shoulder knee:knees knees:knees thigh:knees "
    "nose:mouth cheek:eyes temple:head throat:neck "
)
BOTH_HANDS_TARGETS = frozenset({"hips", "waist", "face", "eyes", "ear", "head_top", "knees"})  # both hands by default
# places a hand goes to (wiping, picking up) -> the place meant
PLACES: dict[str, str] = _pairs(
    "table:table window:window wall:wall desk:table shelf:table counter:table start_point:start"
)  # "start": where the motion began (``spelling.PHRASES`` joins "starting point", "where he started" ...)
CLIMBING = frozenset("stair staircase stairs hill slope ramp platform stool step_up".split())  # style "climb"
WEARY = frozenset("drunk drunken intoxicated dizzy tired exhausted injured hurt old".split())  # slower
WEARY_SPEED = 0.7

# count nouns: "three jumps" gives the count of the action of that name
COUNT_NOUNS = frozenset(
    (
        "time squat jump kick clap wave punch hop bow lunge nod round repetition rep stomp throw stroke swing "
        "spin rotation lap pirouette circle leap twist"
    ).split()
)
STEP_NOUNS = frozenset({"step", "pace", "stride"})
DISTANCE_UNITS: dict[str, float] = _factors(
    "meter:1 metre:1 m:1 cm:0.01 centimeter:0.01 centimetre:0.01 foot:0.3048 ft:0.3048 yard:0.9144 mile:1609 "
)
SECONDS = frozenset({"second", "sec", "s"})

# turning: "a quarter turn", "half a circle", "a full rotation", "three laps"
QUARTER = "quarter"
QUARTER_OF = frozenset({"circle", "turn", "rotation"})
HALF = frozenset({"half", "semicircle"})
HALF_OF = frozenset({"circle", "turn", "rotation", "way", "spin"})
WHOLE = frozenset({"full", "complete", "whole", "entire"})
WHOLE_OF = frozenset({"circle", "turn", "rotation", "spin", "revolution", "round"})
ROUNDS = frozenset({"circle", "lap", "round", "rotation", "revolution", "loop"})  # "3 laps": 3 x 360 deg

DIRECTIONS: dict[str, str] = _pairs(
    "forward:forward ahead:forward straight:forward front:forward onward:forward forth:forward "
    "backward:backward back:backward reverse:backward behind:backward rearward:backward "
    "backwards:backward left:left leftward:left leftwards:left right:right rightward:right "
    "rightwards:right sideways:side sideway:side sidewards:side sideward:side aside:side laterally:side "
    "lateral:side side:side up:up upward:up upwards:up overhead:up skyward:up high:up above:up air:up "
    "ceiling:up sky:up down:down downward:down downwards:down low:down floor:down ground:down "
    "around:around round:around circle:circle circular:circle circles:circle ring:circle loop:circle "
    "curve:curve arc:curve semicircle:curve bend:curve corner:curve clockwise:clockwise "
    "counterclockwise:counterclockwise anticlockwise:counterclockwise diagonal:diagonal "
    "diagonally:diagonal back_and_forth:back_and_forth left_and_right:left_and_right "
    "side_to_side:left_and_right up_and_down:up_and_down zigzag:zigzag zigzagging:zigzag spiral:spiral "
    "figure_eight:figure_eight outward:outward outwards:outward inward:inward inwards:inward "
)
# where a push comes from: "from the left", "in the back", "on the right shoulder"
SOURCES: dict[str, str] = _pairs(
    "front:forward back:backward behind:backward rear:backward left:left right:right side:side"
)
HIT_PLACES: dict[str, str] = _pairs("back:backward rear:backward front:forward chest:forward")
HIT_PARTS = frozenset({"shoulder", "side", "arm", "hip"})
HORIZONTAL = frozenset({"horizontally", "horizontal"})  # direction "side"
RADIUS = frozenset({"radius"})  # "a radius of 2 meters": the size is twice the distance
ACROSS = frozenset({"wide", "across", "diameter", "width", "broad", "long", "length"})  # "3 meters wide": the size
IN_PLACE = frozenset({"place", "spot"})  # "on the spot", "in place"
CLOCKWISE = frozenset({"clockwise", "right"})

SPEEDS: dict[str, float] = _factors(
    "slow:0.7 slowly:0.7 leisurely:0.72 carefully:0.75 cautiously:0.75 casually:0.85 calmly:0.8 "
    "gently:0.8 lazily:0.72 sluggishly:0.65 steadily:0.9 relaxed:0.85 gradually:0.8 quick:1.35 "
    "quickly:1.35 fast:1.4 rapidly:1.45 swiftly:1.35 briskly:1.3 hastily:1.35 hurriedly:1.35 "
    "energetically:1.25 vigorously:1.3 abruptly:1.3 suddenly:1.25 speedily:1.4 sharp:1.3 sharply:1.3 "
    "normal:1 medium:1 moderate:1 moderately:1 regular:1 average:1 "
)
SIZES: dict[str, float] = _factors(
    "small:0.65 little:0.65 slight:0.65 slightly:0.65 bit:0.65 tiny:0.55 short:0.7 light:0.75 "
    "lightly:0.75 half:0.7 shallow:0.65 halfhearted:0.7 partway:0.65 mini:0.6 tight:0.6 narrow:0.65 "
    "big:1.35 large:1.35 huge:1.5 wide:1.3 long:1.4 deep:1.3 deeply:1.3 far:1.4 great:1.3 giant:1.5 "
    "larger:1.4 bigger:1.4 wider:1.3 strongly:1.2 strong:1.25 powerful:1.25 full:1.2 hard:1.2 "
)
INTENSIFIERS = frozenset({"very", "really", "extremely", "quite", "super", "too"})
SIDES: dict[str, str] = _pairs(
    "left:left right:right both:both two:both each:both either:right alternately:alternate "
    "alternating:alternate alternate:alternate "
)
SIDE_WORDS = frozenset(
    {"both", "two", "each", "alternately", "alternating", "alternate", "one", "other"}
)  # "both hands"
ALTERNATING = frozenset({"alternately", "alternating", "alternate"})

# styles named by a word
INSTRUMENTS: dict[str, str] = _pairs(
    "guitar:guitar guitarist:guitar strum:guitar bass:guitar harp:guitar violin:violin violinist:violin "
    "cello:violin drum:drums drummer:drums piano:piano pianist:piano keyboard:piano flute:flute "
    "trumpet:trumpet saxophone:trumpet trombone:trumpet triangle:triangle"
)
SPORTS: dict[str, str] = _pairs(
    "golf:golf putt:golf hockey:golf club:golf tennis:tennis racket:tennis racquet:tennis badminton:tennis "
    "baseball:bat bat:bat cricket:bat"
)
BOXING: dict[str, str] = _pairs("boxing:boxing spar:boxing kickbox:boxing kickboxing:boxing karate:boxing")
ABOVE = frozenset({"above", "up", "high", "overhead", "toward", "towards"})  # "a hand up above the head"
RAISING = frozenset({"raise", "lift"})  # "raises both hands over the head"
PATH_DIRECTIONS = frozenset(
    (
        "forward backward left right side diagonal circle around curve clockwise counterclockwise "
        "back_and_forth left_and_right zigzag figure_eight spiral"
    ).split()
)  # the directions that make a weak travel verb ("moves", "goes") a walk
