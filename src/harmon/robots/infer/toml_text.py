"""A spec draft as commented TOML, in the order of the built-in specs.

Every field the draft guessed carries a ``# guess: ...`` line above it, every field it could not
decide a ``# undecided: ...`` line (the field itself is then empty or absent, so that loading the
spec names it until it is filled in).
"""

from __future__ import annotations

import json
from typing import Any

from harmon.robots.infer.draft import Draft

WIDTH = 110  # wrap lists longer than this

# table -> comment written above it
TABLES: dict[str, str] = {
    "frames": "frames added to the URDF's, fixed to a link: parent link and offset [m]",
    "sole": "the sole as a rectangle in the foot frame (from the foot's collision shapes)",
    "groups": "joint groups; waist, head and the hands may be empty",
    "arms": "shoulder roll joint and the sign that lifts the arm outward; wrist joints; the judge's reach [m]",
    "keypoints": "keypoint frames for evaluation and the agents' geometric checks",
    "retarget.frames": "SMPL joint -> robot frame for shape fitting and IK targets",
    "retarget.t_pose": "the T pose solved on the robot: arms straight out to the sides, joint -> [rad]",
    "retarget.stand_pose": "the standing pose motions start from, joint -> [rad], others zero",
    "execution": "accelerations [rad/s^2] = half the URDF effort over the joint's largest inertia",
    "execution.groups": "per group: acceleration [rad/s^2], simulation kp [N m/rad], armature [kg m^2]",
    "execution.joints": "joints at least twice as fast as their group",
    "editing": 'head_cues: "head" (the head joints), "waist" (the torso turns instead), "none"',
    "collisions": 'link pairs never checked for self-collision, e.g. [["link_a", "link_b"]]',
    "expect": "what `harmon robot check` confirms about the URDF",
}
ORDER = (
    "frames",
    "sole",
    "groups",
    "arms",
    "hands",
    "keypoints",
    "retarget",
    "execution",
    "editing",
    "collisions",
    "expect",
)


def value_text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(float(round(value, 6)) + 0.0)  # a plain float (not numpy's repr), never -0.0
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{_key(k)} = {value_text(v)}" for k, v in value.items()) + " }" if value else "{}"
    if isinstance(value, list | tuple):
        return "[" + ", ".join(value_text(v) for v in value) + "]"
    raise TypeError(f"cannot write {type(value).__name__} as TOML")


def _key(key: str) -> str:
    return key if key.replace("_", "a").replace("-", "a").isalnum() else json.dumps(key)


def _line(key: str, value: Any) -> str:
    text = f"{_key(key)} = {value_text(value)}"
    if len(text) <= WIDTH or not isinstance(value, list | tuple) or not value:
        return text
    lines, current = [], f"{_key(key)} = ["
    indent = " " * len(current)
    for k, item in enumerate(value):
        piece = value_text(item) + ("," if k < len(value) - 1 else "]")
        if len(current) + len(piece) + 1 > WIDTH and current.strip() not in ("", f"{_key(key)} = ["):
            lines.append(current.rstrip())
            current = indent
        current += piece + " "
    lines.append(current.rstrip())
    return "\n".join(lines)


def _notes(draft: Draft, dotted: str) -> list[str]:
    out = []
    if dotted in draft.guesses:
        out.append(f"# guess: {draft.guesses[dotted]}")
    if dotted in draft.undecided:
        out.append(f"# undecided: {draft.undecided[dotted]}")
    return out


def _table(draft: Draft, dotted: str, content: dict[str, Any]) -> list[str]:
    out = [""]
    if dotted in TABLES:
        out.append(f"# {TABLES[dotted]}")
    out += _notes(draft, dotted)
    out.append(f"[{dotted}]")
    subtables = []
    for key, value in content.items():
        if isinstance(value, dict) and (
            key in ("fingers", "frames", "t_pose", "stand_pose", "groups", "joints") or dotted == "hands"
        ):
            subtables.append((f"{dotted}.{key}", value))
            continue
        out += _notes(draft, f"{dotted}.{key}")
        out.append(_line(key, value))
    for sub, value in subtables:
        out += _table(draft, sub, value)
    return out


def spec_text(draft: Draft, header: list[str]) -> str:
    """The draft as TOML; ``header`` lines become the opening comment."""
    lines = [f"# {h}" if h else "#" for h in header]
    top = {k: v for k, v in draft.values.items() if not isinstance(v, dict)}
    for key, value in top.items():
        lines += _notes(draft, key)
        lines.append(_line(key, value))
    for table in ORDER:
        content = draft.values.get(table)
        if content is None and table not in draft.undecided:
            continue
        if table in ("retarget", "hands"):
            for sub, value in (content or {}).items():
                lines += _table(draft, f"{table}.{sub}", value)
            continue
        lines += _table(draft, table, content or {})
    return "\n".join(lines) + "\n"
