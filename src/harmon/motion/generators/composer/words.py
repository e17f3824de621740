"""Words that modify or connect actions: body parts, directions, speeds, sizes, numbers, connectors,
stop words, irregular forms, common misspellings and multi-word phrases."""

from __future__ import annotations

# words that name an arm or a leg (for side modifiers) and other nouns that take a plural
ARM_WORDS = frozenset({"hand", "arm", "fist", "elbow", "palm", "finger", "wrist", "thumb"})
LEG_WORDS = frozenset({"leg", "foot", "knee", "toe", "heel", "ankle", "thigh"})
BODY_PARTS = frozenset({
    "head", "face", "hip", "waist", "chest", "belly", "stomach", "mouth", "ear", "eye", "forehead", "chin",
    "neck", "shoulder", "knee", "hair", "nose", "cheek", "heart", "breast", "temple", "thigh", "brow", "sweat", "throat",
})  # fmt: skip
NOUNS = ARM_WORDS | LEG_WORDS | BODY_PARTS | frozenset({"step", "time", "circle", "meter", "degree", "second", "squat", "jump", "kick", "clap", "wave", "punch", "turn", "lap", "round", "stride", "pace", "hop", "bow", "lunge"})

# body-part words -> the landmark a hand goes to
TARGET_ALIASES = {
    "hip": "hips", "waist": "waist", "side": "hips", "face": "face", "eye": "eyes", "eyes": "eyes",
    "mouth": "mouth", "lips": "mouth", "chin": "chin", "ear": "ear", "ears": "ear", "neck": "neck",
    "chest": "chest", "heart": "heart", "breast": "chest", "stomach": "belly", "belly": "belly",
    "tummy": "belly", "head": "head", "hair": "head_top", "forehead": "forehead", "shoulder": "shoulder",
    "knee": "knees", "knees": "knees", "thigh": "knees", "nose": "mouth", "cheek": "eyes", "temple": "head", "throat": "neck",
}  # fmt: skip

# count nouns: "three jumps" gives the count of the action of that name
COUNT_NOUNS = frozenset({"time", "squat", "jump", "kick", "clap", "wave", "punch", "hop", "bow", "lunge", "nod", "round", "repetition", "rep", "stomp", "throw", "stroke", "swing", "spin", "rotation", "lap", "pirouette", "circle", "leap", "twist"})
STEP_NOUNS = frozenset({"step", "pace", "stride"})
DISTANCE_UNITS = {"meter": 1.0, "metre": 1.0, "m": 1.0, "cm": 0.01, "centimeter": 0.01, "centimetre": 0.01, "foot": 0.3048, "ft": 0.3048, "yard": 0.9144, "mile": 1609.0}
SECONDS = frozenset({"second", "sec", "s"})

DIRECTIONS: dict[str, str] = {
    "forward": "forward", "ahead": "forward", "straight": "forward", "front": "forward", "onward": "forward", "forth": "forward",
    "backward": "backward", "back": "backward", "reverse": "backward", "behind": "backward", "rearward": "backward", "backwards": "backward",
    "left": "left", "leftward": "left", "leftwards": "left", "right": "right", "rightward": "right", "rightwards": "right",
    "sideways": "side", "sideway": "side", "sidewards": "side", "sideward": "side", "aside": "side", "laterally": "side", "lateral": "side", "side": "side",
    "up": "up", "upward": "up", "upwards": "up", "overhead": "up", "skyward": "up", "high": "up", "above": "up", "air": "up", "ceiling": "up", "sky": "up",
    "down": "down", "downward": "down", "downwards": "down", "low": "down", "floor": "down", "ground": "down",
    "around": "around", "round": "around",
    "circle": "circle", "circular": "circle", "circles": "circle", "ring": "circle", "loop": "circle",
    "curve": "curve", "arc": "curve", "semicircle": "curve", "bend": "curve", "corner": "curve",
    "clockwise": "clockwise", "counterclockwise": "counterclockwise", "anticlockwise": "counterclockwise",
    "diagonal": "diagonal", "diagonally": "diagonal",
    "back_and_forth": "back_and_forth", "left_and_right": "left_and_right", "side_to_side": "left_and_right", "up_and_down": "up_and_down",
    "zigzag": "forward",
}  # fmt: skip
SPEEDS = {
    "slow": 0.7, "slowly": 0.7, "leisurely": 0.72, "carefully": 0.75, "cautiously": 0.75, "casually": 0.85, "calmly": 0.8,
    "gently": 0.8, "lazily": 0.72, "sluggishly": 0.65, "steadily": 0.9, "relaxed": 0.85, "gradually": 0.8,
    "quick": 1.35, "quickly": 1.35, "fast": 1.4, "rapidly": 1.45, "swiftly": 1.35, "briskly": 1.3, "hastily": 1.35,
    "hurriedly": 1.35, "energetically": 1.25, "vigorously": 1.3, "abruptly": 1.3, "suddenly": 1.25, "speedily": 1.4,
    "sharp": 1.3, "sharply": 1.3, "normal": 1.0, "medium": 1.0, "moderate": 1.0, "moderately": 1.0, "regular": 1.0, "average": 1.0,
}  # fmt: skip
SIZES = {
    "small": 0.65, "little": 0.65, "slight": 0.65, "slightly": 0.65, "bit": 0.65, "tiny": 0.55, "short": 0.7,
    "light": 0.75, "lightly": 0.75, "half": 0.7, "shallow": 0.65, "halfhearted": 0.7, "partway": 0.65, "mini": 0.6,
    "tight": 0.6, "narrow": 0.65, "big": 1.35, "large": 1.35, "huge": 1.5, "wide": 1.3, "long": 1.4, "deep": 1.3, "deeply": 1.3, "far": 1.4,
    "great": 1.3, "giant": 1.5, "larger": 1.4, "bigger": 1.4, "wider": 1.3, "strongly": 1.2, "strong": 1.25, "powerful": 1.25, "full": 1.2, "hard": 1.2,
}  # fmt: skip
INTENSIFIERS = frozenset({"very", "really", "extremely", "quite", "super", "too"})
SIDES = {"left": "left", "right": "right", "both": "both", "two": "both", "each": "both", "either": "right", "alternately": "alternate", "alternating": "alternate", "alternate": "alternate"}

# connectors between clauses
SEQUENCE_WORDS = frozenset({"then", "afterwards", "afterward", "later", "finally", "lastly", "eventually", "subsequently", "next", "before", "until", "till", "thereafter", "followed"})
SIMULTANEOUS_WORDS = frozenset({"while", "whilst", "meanwhile", "simultaneously", "during", "as", "whereas"})
NEGATIONS = frozenset({"not", "without", "never", "no", "nor"})

STOPWORDS = frozenset({
    "a", "an", "the", "this", "that", "these", "those", "his", "her", "its", "their", "my", "your", "our", "him", "them",
    "it", "he", "she", "they", "person", "man", "woman", "human", "someone", "somebody", "robot", "humanoid", "subject",
    "figure", "guy", "individual", "people", "character", "actor", "boy", "girl", "lady", "gentleman", "child", "kid",
    "player", "dancer", "athlete", "boxer", "soldier", "fighter", "runner", "walker", "jumper", "body", "is", "are", "was", "were", "be", "been", "being", "am", "does", "did", "do",
    "doing", "has", "have", "had", "having", "get", "receive", "will", "would", "can", "could", "should", "may", "might", "must",
    "shall", "to", "of", "in", "on", "at", "with", "by", "for", "from", "into", "onto", "over", "under", "and", "or",
    "but", "so", "then", "some", "any", "which", "who", "whom", "what", "where", "there", "here", "himself", "herself",
    "itself", "themselves", "oneself", "one", "also", "just", "very", "really", "again", "still", "like", "if",
    "though", "although", "because", "slightly", "bit", "begin", "begins", "start", "starts", "starting", "started",
    "try", "tries", "trying", "attempt", "seem", "seems", "appear", "appears", "make", "makes", "making", "made",
    "perform", "performs", "performing", "performed", "give", "gives", "execute", "executes", "motion", "motions",
    "movement", "movements", "gesture", "gestures", "action", "actions", "way", "manner", "fashion", "style",
    "position", "posture", "pose", "kind", "sort", "type", "sequence", "series", "something", "thing", "object",
    "while", "as", "when", "after", "about", "around", "towards", "toward", "through", "across", "along", "off", "out",
    "within", "between", "against", "upon", "than", "too", "same", "other", "another", "each", "every", "all",
    "both", "few", "several", "many", "more", "most", "much", "such", "own", "stop", "until", "first", "second",
    "now", "once", "ready", "quite", "rather", "somewhat", "almost", "nearly", "approximately", "roughly", "about",
    "continue", "continues", "keep", "keeps", "going", "use", "uses", "using", "simple", "basic", "normal", "original",
    "himself", "air", "place", "spot", "way", "time", "moment", "while", "further", "forth", "front", "behind",
})  # fmt: skip
FILLER = frozenset({
    "motion", "movement", "gesture", "action", "something", "object", "thing", "item", "stuff", "way", "manner", "pose",
    "position", "posture", "series", "sequence", "kind", "sort", "type", "bit", "part", "area", "room", "floor",
    "ground", "table", "desk", "chair", "wall", "window", "ball", "box", "start", "starting", "end", "direction",
    "speed", "pace", "distance", "path", "line", "track", "route", "location", "spot", "place", "front", "side",
    "back", "support", "help", "activity", "exercise", "routine", "shape", "pattern", "number", "couple", "while",
    "again", "once", "moment", "instance", "time", "amount", "level", "height", "size", "length", "axis", "origin",
    "point", "music", "song", "rhythm", "beat", "lot", "body", "upper", "lower", "whole", "entire", "full", "sudden",
    "hand", "arm", "leg", "foot", "feet", "head", "obstacle", "step", "original", "initial", "previous", "same",
    "take", "away", "play", "single", "successive", "complete", "radius", "together", "extended", "compensate",
    "need", "pass", "hold", "touch", "draw", "target", "track", "air", "there", "short", "again", "hat", "wear",
    "interact", "interaction", "complex", "repeat", "repeats", "mimic", "imitate", "pretend", "show", "display", "try", "attempt",
})  # fmt: skip

IRREGULAR: dict[str, str] = {
    "ran": "run", "running": "run", "runs": "run", "threw": "throw", "thrown": "throw", "stood": "stand",
    "took": "take", "taken": "take", "bent": "bend", "knelt": "kneel", "kneeled": "kneel", "sat": "sit",
    "sitting": "sit", "made": "make", "gave": "give", "given": "give", "shook": "shake", "shaken": "shake",
    "held": "hold", "swung": "swing", "spun": "spin", "spinning": "spin", "went": "go", "gone": "go", "goes": "go",
    "came": "come", "did": "do", "does": "do", "done": "do", "got": "get", "gotten": "get", "getting": "get",
    "fell": "fall", "fallen": "fall", "leapt": "leap", "leaped": "leap", "caught": "catch", "struck": "strike",
    "hit": "hit", "hitting": "hit", "put": "put", "putting": "put", "feet": "foot", "stepped": "step",
    "stepping": "step", "hopped": "hop", "hopping": "hop", "jogged": "jog", "jogging": "jog", "clapped": "clap",
    "clapping": "clap", "dropped": "drop", "dropping": "drop", "stopped": "stop", "stopping": "stop",
    "flapped": "flap", "flapping": "flap", "slipped": "slip", "tripped": "trip", "tripping": "trip",
    "skipped": "skip", "skipping": "skip", "nodded": "nod", "nodding": "nod", "grabbed": "grab",
    "grabbing": "grab", "hugged": "hug", "hugging": "hug", "patted": "pat", "patting": "pat", "squatted": "squat",
    "squatting": "squat", "swimming": "swim", "swam": "swim", "sprinted": "sprint", "rubbing": "rub",
    "rubbed": "rub", "stirred": "stir", "stirring": "stir", "dancing": "dance", "lying": "lie", "lay": "lie",
    "waving": "wave", "raising": "raise", "raises": "raise", "raised": "raise", "wiping": "wipe", "taking": "take",
    "making": "make", "doing": "do", "leaves": "leave", "left": "left", "people": "person", "men": "man",
    "women": "woman", "knees": "knee", "steps": "step", "arms": "arm", "hands": "hand", "legs": "leg",
    "began": "begin", "begun": "begin", "brought": "bring", "flew": "fly", "flown": "fly", "sunk": "sink",
    "sank": "sink", "bit": "bit", "slid": "slide", "hid": "hide", "swept": "sweep", "rode": "ride", "led": "lead",
    "shot": "shoot", "spread": "spread", "cut": "cut", "set": "set", "lost": "lose", "kept": "keep", "felt": "feel",
    "crept": "creep", "wound": "wind", "rose": "rise", "risen": "rise", "arose": "arise", "ate": "eat",
    "eaten": "eat", "drank": "drink", "drunk": "drunk", "thumbs": "thumb", "fists": "fist", "fingers": "finger",
    "waltzes": "waltz", "lunges": "lunge", "lunging": "lunge", "boxing": "boxing", "fencing": "fencing",
    "circling": "circling", "waves": "wave", "pushed": "push", "pushing": "push", "shoved": "shove",
    "circles": "circle", "curves": "curve", "degrees": "degree", "seconds": "second", "meters": "meter",
    "metres": "metre", "times": "time", "jumps": "jump", "squats": "squat", "kicks": "kick", "claps": "clap",
    "punches": "punch", "crosses": "cross", "touches": "touch", "reaches": "reach", "stretches": "stretch",
    "catches": "catch", "wipes": "wipe", "dances": "dance", "poses": "pose", "rises": "rise", "hops": "hop",
    "bows": "bow", "nods": "nod", "looks": "look", "turns": "turn", "walks": "walk", "sways": "sway",
}  # fmt: skip
TYPOS: dict[str, str] = {
    "wals": "walks", "walkes": "walks", "wakling": "walking", "walkign": "walking", "wlaks": "walks", "trun": "turn",
    "foreward": "forward", "forwards": "forward", "fowards": "forward", "foward": "forward", "quater": "quarter",
    "squad": "squat", "squads": "squats", "sqatted": "squatted", "sqaut": "squat", "cirle": "circle",
    "cricle": "circle", "rigth": "right", "rihgt": "right", "sholder": "shoulder", "degress": "degrees",
    "perfoms": "performs", "preforms": "performs", "joggs": "jogs", "wawing": "waving",
    "bendig": "bending", "beeing": "being", "counte": "counter", "conterclockwise": "counterclockwise",
    "contercounterclockwise": "counterclockwise", "counterclock": "counterclockwise", "anticlock": "counterclockwise",
    "strid": "stride", "litlle": "little", "continiues": "continues", "subect": "subject", "somesone": "someone",
    "persond": "person", "peron": "person", "thean": "then", "hight": "height", "spining": "spinning", "ist": "is",
    "tu": "to", "denn": "then", "backwords": "backwards", "bakwards": "backwards", "bak": "back", "okay": "ok",
    "hes": "he", "shes": "she", "theyre": "they", "thier": "their", "teh": "the", "adn": "and", "wiht": "with",
    "lef": "left", "leftside": "left", "rightside": "right", "rightt": "right", "lefthand": "left hand",
    "righthand": "right hand", "handed": "hand", "armed": "arm", "legged": "leg", "footed": "foot",
}  # fmt: skip

# multi-word phrases joined into one token before matching (order matters: longer first)
PHRASES: list[tuple[str, str]] = [
    ("counter clockwise", "counterclockwise"), ("anti clockwise", "counterclockwise"), ("counter clock wise", "counterclockwise"),
    ("clock wise", "clockwise"),
    ("back and forth", "back_and_forth"), ("forth and back", "back_and_forth"), ("to and fro", "back_and_forth"),
    ("forward and backward", "back_and_forth"), ("forwards and backwards", "back_and_forth"),
    ("backward and forward", "back_and_forth"), ("backwards and forwards", "back_and_forth"),
    ("left and right", "left_and_right"), ("right and left", "left_and_right"), ("side to side", "side_to_side"),
    ("up and down", "up_and_down"), ("down and up", "up_and_down"),
    ("one after another", "alternately"), ("one after the other", "alternately"),
    ("again and again", "repeatedly"), ("over and over", "repeatedly"), ("all fours", "all_fours"),
    ("thumbs up", "thumbs_up"), ("thumb up", "thumbs_up"), ("thumbs down", "thumbs_down"), ("thumb down", "thumbs_down"),
    ("peace sign", "v_sign"), ("victory sign", "v_sign"), ("v sign", "v_sign"), ("peace gesture", "v_sign"),
    ("ok sign", "ok_sign"), ("ok gesture", "ok_sign"), ("okay sign", "ok_sign"), ("ok symbol", "ok_sign"),
    ("high five", "high_five"), ("jumping jacks", "jumping_jack"), ("jumping jack", "jumping_jack"),
    ("jumping jax", "jumping_jack"), ("star jump", "jumping_jack"), ("star jumps", "jumping_jack"),
    ("t pose", "t_pose"), ("about face", "about_face"), ("tip toe", "tip_toe"), ("tip toes", "tip_toe"),
    ("one legged", "one_legged"), ("one leg", "one leg"), ("on the spot", "on spot"), ("in place", "in place"),
    ("pick up", "pick_up"), ("picks up", "pick_up"), ("picked up", "pick_up"), ("picking up", "pick_up"),
    ("put down", "put_down"), ("puts down", "put_down"), ("putting down", "put_down"), ("sets down", "put_down"),
    ("stand up", "stand_up"), ("stands up", "stand_up"), ("standing up", "stand_up"), ("stood up", "stand_up"),
    ("gets up", "stand_up"), ("get up", "stand_up"), ("getting up", "stand_up"), ("got up", "stand_up"),
    ("upper body", "upper_body"), ("reach out", "reach_out"), ("reaches out", "reach_out"),
    ("after that", "then"), ("after this", "then"), ("after which", "then"), ("and then", "then"),
    ("at the same time", "simultaneously"), ("in the meantime", "meanwhile"), ("at once", "simultaneously"),
    ("followed by", "then"), ("as if", "like"), ("as though", "like"), ("such as", "like"), ("as well", "also"),
    ("a couple of", "2"), ("a couple", "2"), ("a few", "3"), ("a pair of", "2"), ("multiple", "3"), ("several", "3"),
    ("a lot of", "3"), ("some more steps", "3 steps"), ("some steps", "3 steps"), ("some meters", "3 meters"), ("some metres", "3 meters"), ("few steps", "3 steps"), ("a step", "1 step"), ("a stride", "1 stride"),
    ("step up", "step_up"), ("hook punch", "hook_punch"), ("twist dance", "twist_dance"),
    ("dance like", "dance"), ("cha cha cha", "cha"), ("cha cha", "cha"),
]  # fmt: skip
NUMBER_WORDS: dict[str, float] = {
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
    "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15, "sixteen": 16,
    "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20, "thirty": 30, "forty": 40, "fifty": 50,
    "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90, "hundred": 100,
}  # fmt: skip
COUNT_WORDS = {"once": 1, "twice": 2, "thrice": 3, "repeatedly": 3, "several": 3, "triple": 3, "double": 2}
