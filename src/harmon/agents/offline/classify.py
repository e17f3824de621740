"""Offline classify: the paper's three criteria, read from the words of the body description.

1. a positional reference to the face, head, chest, hip or waist, or to up, down, left, right or
   forward; 2. only the limbs move; 3. nothing fast.
"""

from __future__ import annotations

import re

from harmon.agents.offline.words import normalise, without_idioms
from harmon.agents.schemas import NOTHING

BODY_PLACES = (
    r"\b(face|head|forehead|chin|mouth|nose|ears?|eyes?|cheeks?|neck|chest|heart|breast|hips?|waist|"
    r"belly|stomach|sides? of (his|her|its|the) head)\b"
)
DIRECTIONS = (
    r"\b(up|upward|upwards|down|downward|downwards|above|overhead|over (his|her|its|their|the) head|"
    r"(?:to|toward|towards|on|at) (?:the|his|her|its|their) (?:left|right)|(?:left|right)wards?|forward|forwards|"
    r"in front|ahead|out to the side|to the sides?|sideways|outward)\b"
)
RAISING = r"\b(rais\w*|lift\w*|hold\w* up|reach\w* up|put\w* up)\b"
WHOLE_BODY = (
    r"\b(walk\w*|run\w*|jog\w*|jump\w*|hop\w*|skip\w*|squat\w*|crouch\w*|kneel\w*|sit\w*|sat_down|"
    r"(stand|stands|standing|stood|get|gets|getting|got)_up|(lie|lies|lying|lay)_down|"
    r"kick\w*|step\w*|turn\w*|spin\w*|rotat\w*|bow\w*|bend\w*|lean\w*|lunge\w*|danc\w*|sway\w*|twist\w*|"
    r"stretch\w*|climb\w*|fall\w*|crawl\w*|lie|lies|lying|march\w*|pace\w*|leg|legs|knee|knees|foot|feet)\b"
)
FAST = (
    r"\b(punch\w*|jab\w*|throw\w*|toss\w*|hit\w*|strik\w*|slap\w*|swing\w*|wav\w*|clap\w*|shak\w*|"
    r"flap\w*|box\w*|fight\w*|quick\w*|fast|rapid\w*|vigorous\w*|frantic\w*|hurr\w*|dash\w*|swat\w*)\b"
)
LIMBS = r"\b(hand|hands|arm|arms|fist|fists|palm|palms|finger|fingers|wrist|wrists|elbow|elbows)\b"


def classify_answer(text: str) -> dict:
    """The classify role's JSON for the body description ``text``."""
    words = without_idioms(normalise(text))
    if words == normalise(NOTHING) or not re.search(LIMBS, words):
        return {"reasoning": "no arm or hand motion to adjust", "judge": False}
    reasons = []
    place = re.search(BODY_PLACES, words) or re.search(DIRECTIONS, words) or re.search(RAISING, words)
    if not place:
        reasons.append(
            "it has no positional reference to the face, head, chest, hip, waist, up, down, left, right or forward"
        )
    else:
        where = place.group(0)
        reasons.append(f"it places a limb by {where!r}")
    body = re.search(WHOLE_BODY, words)
    if body:
        reasons.append(f"more than the limbs moves ({body.group(0)!r})")
    fast = re.search(FAST, words)
    if fast:
        reasons.append(f"it has a fast movement ({fast.group(0)!r})")
    ok = bool(place) and not body and not fast
    verdict = "wrist adjustment can help" if ok else "wrist adjustment cannot help"
    return {"reasoning": f"{verdict}: " + "; ".join(reasons), "judge": ok}
