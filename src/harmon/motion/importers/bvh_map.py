"""Mappings from BVH joints to the 22-joint SMPL skeleton: presets, auto-detection, user files.

A mapping gives, for every SMPL joint, either one BVH joint name or a weighted blend of BVH joint
positions (``{"Hips": 0.45, "Spine": 0.55}``: a point on the bone between them), for skeletons whose
spine has fewer joints than SMPL's three. A user mapping is a JSON file::

    {"pelvis": "Hips", "l_hip": "LeftUpLeg", ..., "scale": 0.01, "up": "y"}

(``scale`` [m per file unit] and ``up`` are optional: by default both are detected; the joints may
also sit under a ``"joints"`` key). ``bvh_map`` may also name a preset.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harmon.errors import InputError
from harmon.skeleton import JOINT_NAMES

JointSpec = str | dict[str, float]  # one BVH joint, or BVH joint -> weight (weights sum to 1)


@dataclass(frozen=True)
class BvhMapping:
    name: str  # preset name or the mapping file's path
    joints: dict[str, JointSpec]  # SMPL joint name -> spec, all 22 joints
    scale: float | None = None  # [m / file unit]; None: detect from the body height
    up: str | None = None  # "y", "z", "-y", ...; None: detect from the body

    def bvh_joints(self) -> set[str]:
        names: set[str] = set()
        for spec in self.joints.values():
            names.update([spec] if isinstance(spec, str) else spec)
        return names


# Bandai Namco Research Motion Dataset: a two-joint spine (Spine, Chest) between Hips and Neck.
# SMPL's spine1/spine2 are placed on those bones at SMPL's proportions along the pelvis-neck chain.
BANDAI: dict[str, JointSpec] = {
    "pelvis": "Hips",
    "spine1": {"Hips": 0.45, "Spine": 0.55},
    "spine2": {"Spine": 0.5, "Chest": 0.5},
    "spine3": "Chest",
    "neck": "Neck",
    "head": "Head",
    **{
        f"{s}_{smpl}": f"{bvh}_{side}"
        for s, side in (("l", "L"), ("r", "R"))
        for smpl, bvh in (
            ("hip", "UpperLeg"),
            ("knee", "LowerLeg"),
            ("ankle", "Foot"),
            ("foot", "Toes"),
            ("collar", "Shoulder"),
            ("shoulder", "UpperArm"),
            ("elbow", "LowerArm"),
            ("wrist", "Hand"),
        )
    },
}

# The 22-joint SMPL skeleton as HumanML3D / MoMask tools write it (smpl22_template.bvh).
SMPL22: dict[str, JointSpec] = {
    "pelvis": "Hips",
    "spine1": "Spine",
    "spine2": "Spine1",
    "spine3": "Spine2",
    "neck": "Neck",
    "head": "Head",
    **{
        f"{s}_{smpl}": f"{side}{bvh}"
        for s, side in (("l", "Left"), ("r", "Right"))
        for smpl, bvh in (
            ("hip", "UpLeg"),
            ("knee", "Leg"),
            ("ankle", "Foot"),
            ("foot", "Toe"),
            ("collar", "Shoulder"),
            ("shoulder", "Arm"),
            ("elbow", "ForeArm"),
            ("wrist", "Hand"),
        )
    },
}

PRESETS: dict[str, BvhMapping] = {
    "bandai": BvhMapping("bandai", BANDAI),
    "smpl22": BvhMapping("smpl22", SMPL22),
}


def detect_preset(bvh_names: set[str] | tuple[str, ...], source: str) -> BvhMapping:
    """The preset whose joints all exist in the file; a clear error when none fits."""
    names = set(bvh_names)
    for preset in PRESETS.values():
        if preset.bvh_joints() <= names:
            return preset
    raise InputError(
        source,
        f"no BVH joint-name preset fits this skeleton (presets: {', '.join(PRESETS)}; joints in the"
        f" file: {', '.join(sorted(names))}); pass a JSON mapping with bvh_map / --bvh-map",
    )


def _parse_spec(value: Any, key: str, source: str) -> JointSpec:
    if isinstance(value, str):
        return value
    if isinstance(value, dict) and value and all(isinstance(v, (int, float)) for v in value.values()):
        total = float(sum(value.values()))
        if total <= 0:
            raise InputError(source, f"mapping for {key!r} has weights that do not sum to > 0")
        return {str(k): float(v) / total for k, v in value.items()}
    raise InputError(source, f"mapping for {key!r} must be a BVH joint name or {{name: weight}}")


def mapping_from_dict(data: dict[str, Any], source: str) -> BvhMapping:
    """Validate a user mapping (the JSON file's content)."""
    if not isinstance(data, dict):
        raise InputError(source, "a BVH mapping must be a JSON object {smpl_joint: bvh_joint, ...}")
    joints_data = data.get("joints", {k: v for k, v in data.items() if k not in ("scale", "up")})
    unknown = sorted(set(joints_data) - set(JOINT_NAMES))
    if unknown:
        raise InputError(source, f"BVH mapping names unknown SMPL joints {unknown}; valid: {', '.join(JOINT_NAMES)}")
    missing = [j for j in JOINT_NAMES if j not in joints_data]
    if missing:
        raise InputError(source, f"BVH mapping lacks SMPL joints: {', '.join(missing)}")
    joints = {k: _parse_spec(joints_data[k], k, source) for k in JOINT_NAMES}
    scale = data.get("scale")
    if scale is not None and not (isinstance(scale, (int, float)) and scale > 0):
        raise InputError(source, f"mapping 'scale' must be a positive number [m per unit], got {scale!r}")
    up = data.get("up")
    if up is not None:
        from harmon.motion.canonical import up_axis_rotation

        up_axis_rotation(str(up))  # validates
    return BvhMapping(source, joints, None if scale is None else float(scale), up)


def resolve_mapping(
    bvh_map: str | Path | dict[str, Any] | BvhMapping | None, bvh_names: tuple[str, ...], source: str
) -> BvhMapping:
    """The mapping to use: auto-detected preset, a preset name, a JSON file, or a dict."""
    if bvh_map is None:
        return detect_preset(bvh_names, source)
    if isinstance(bvh_map, BvhMapping):
        return bvh_map
    if isinstance(bvh_map, dict):
        return mapping_from_dict(bvh_map, "bvh_map")
    if str(bvh_map) in PRESETS:
        return PRESETS[str(bvh_map)]
    path = Path(bvh_map)
    if not path.is_file():
        raise InputError(str(path), f"no such BVH mapping file (or preset: {', '.join(PRESETS)})")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(str(path), f"BVH mapping is not valid JSON ({exc})") from None
    return mapping_from_dict(data, str(path))
